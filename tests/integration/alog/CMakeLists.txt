# Black-box tests: the real programs on real logs. Each depends on the tools it runs.
set(ALOG_TOOLS aloggrep alogscan alogclip alogrm alogsort alogcat alogsplit alogpare alogiter
               aloghelm alogcd alogavg alogmhash alogeval)
# On logs of our own making: no shared fixtures needed.
foreach(t alog_damaged alog_gzip alog_cli)
  moos_unit_test(test_${t} SOURCES test_${t}.cpp LIBS alog moos_logger LABELS integration)
  add_dependencies(test_${t} ${ALOG_TOOLS})
endforeach()
# On the original's logs and outputs (../shared).
foreach(t alog_fixtures alog_toolbox)
  moos_unit_test(test_${t} SOURCES test_${t}.cpp LABELS integration NEEDS_SHARED)
  add_dependencies(test_${t} ${ALOG_TOOLS})
endforeach()

# The original tools' outputs, one CTest test per golden command (test_alog_golden.cpp). The
# rows are read here so that each fails on its own; without ../shared one test says it skips.
moos_test_executable(test_alog_golden SOURCES test_alog_golden.cpp)
add_dependencies(test_alog_golden ${ALOG_TOOLS})
set(golden_commands ${MOOSIVP_SHARED_DIR}/fixtures/logs/alpha_warp10/tools/golden/COMMANDS.tsv)
set(golden_rows)
if(EXISTS ${golden_commands})
  file(STRINGS ${golden_commands} golden_lines)
  foreach(line ${golden_lines})
    if(line MATCHES "^([a-z0-9_]+)\t")
      list(APPEND golden_rows ${CMAKE_MATCH_1})
    endif()
  endforeach()
endif()
foreach(row ${golden_rows})
  moos_add_test(alog_golden_${row} COMMAND test_alog_golden --run_test=${row} --color_output=no
                --log_level=warning NEEDS_SHARED LABELS integration TIMEOUT 120)
endforeach()
if(NOT golden_rows)
  moos_add_test(alog_golden COMMAND test_alog_golden NEEDS_SHARED LABELS integration)
endif()
