# Black-box tests: the real programs on real logs. Each depends on the tools it runs.
set(ALOG_TOOLS aloggrep alogscan alogclip)
foreach(t alog_fixtures alog_damaged)
  moos_unit_test(test_${t} SOURCES test_${t}.cpp LABELS integration)
  add_dependencies(test_${t} ${ALOG_TOOLS})
endforeach()
