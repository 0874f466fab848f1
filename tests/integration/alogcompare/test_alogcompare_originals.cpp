// Two runs of the original's Alpha mission (../shared: the reference run and the older
// alpha_warp10 run) agree within the tolerances the mission tests hold ours to: the
// tolerances are not looser than the original's own run-to-run spread needs.
#include <boost/test/unit_test.hpp>
#include <string>

#include "ToolRun.h"

BOOST_AUTO_TEST_CASE(the_originals_alpha_runs_agree) {
  ScratchDir d;
  // The reference folder holds .alog.gz; gunzip keeps the test independent of the reader.
  const std::string gz =
      (fixtures() / "s1_alpha" / "MOOSLog_22_12_2026_____02_15_23.alog.gz").string();
  BOOST_REQUIRE(
      std::system(("gzip -dc '" + gz + "' > '" + (d.path / "ref.alog").string() + "'").c_str()) ==
      0);
  const std::string older = (fixtures() / "alpha_warp10" / "alpha_warp10.alog").string();
  const ToolResult r =
      runTool("alogcompare",
              "ref.alog '" + older +
                  "' --vars=RETURN,DEPLOY,MISSION,WPT_INDEX,PREV,NEXT,TEST,CINFO,SUMMARY "
                  "--end=MISSION=complete --value_tol=1 --time_tol=1 --time_pct=1 --track_tol=1",
              d.path);
  BOOST_TEST_MESSAGE(r.out);
  BOOST_TEST(r.code == 0);
  BOOST_TEST(r.out.find("Largest time difference of matched events: 0.5 s") != std::string::npos);
}
