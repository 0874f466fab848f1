# Black-box tests: the real programs on real logs. Each depends on the tools it runs.
set(ALOG_TOOLS aloggrep alogscan alogclip alogrm alogsort alogcat alogsplit alogpare alogiter
               aloghelm alogcd alogavg alogmhash alogeval)
foreach(t alog_fixtures alog_toolbox alog_damaged)
  moos_unit_test(test_${t} SOURCES test_${t}.cpp LABELS integration)
  add_dependencies(test_${t} ${ALOG_TOOLS})
endforeach()
