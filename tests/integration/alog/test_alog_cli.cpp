// The tools' command lines as a user meets them, on small files of our own: help and
// version, the original's answers to an argument it does not know, and the reports that
// need no original log (alogavg's guide example, alogcd's collisions).
#include <boost/test/unit_test.hpp>
#include <fstream>

#include "SyntheticLog.h"
#include "ToolRun.h"

BOOST_AUTO_TEST_CASE(every_tool_has_help_and_version) {
  ScratchDir d;
  for (const char* tool :
       {"aloggrep", "alogscan", "alogclip", "alogrm", "alogsort", "alogcat", "alogsplit",
        "alogpare", "alogiter", "aloghelm", "alogcd", "alogavg", "alogmhash", "alogeval"}) {
    BOOST_TEST_CONTEXT(tool) {
      const ToolResult h = runTool(tool, "-h", d.path);
      BOOST_TEST(h.code == 0);
      BOOST_TEST(h.out.find("Usage:") != std::string::npos);
      const ToolResult v = runTool(tool, "--version", d.path);
      BOOST_TEST(v.code == 0);
      BOOST_TEST(v.out.find(tool) != std::string::npos);
      BOOST_TEST(runTool(tool, "--bogus_option", d.path).code != 0);
    }
  }
}

BOOST_AUTO_TEST_CASE(unknown_arguments_get_the_originals_answer) {
  ScratchDir d;
  std::ofstream(d.path / "in.alog") << syntheticAlog(10);
  // alogclip has no -q and says so on stdout, as the original.
  const ToolResult clip = runTool("alogclip", "in.alog 1 2 -q", d.path);
  BOOST_TEST(clip.code == 1);
  BOOST_TEST(clip.out == "Unhandled argument: -q\n");
  std::ofstream(d.path / "xy.log") << "1 2\n";
  const ToolResult avg = runTool("alogavg", "--file=xy.log", d.path);
  BOOST_TEST(avg.code == 1);
  BOOST_TEST(avg.out ==
             "Unhandled command line argument: --file=xy.log\n"
             "Use --help for usage. Exiting.   \n");
}

BOOST_AUTO_TEST_CASE(alogavg_guide_example) {
  ScratchDir d;
  std::ofstream(d.path / "file.log")
      << "2 289.09\n1 357.331\n2 287.762\n1 358.505\n2 289.645\n1 358.952\n";
  const ToolResult r = runTool("alogavg", "file.log", d.path);
  BOOST_TEST(r.code == 0);
  BOOST_TEST(r.out ==
             "1  358.262667  357.331  358.952  0.683596\n"
             "2  288.832333  287.762  289.645  0.790028\n");
  BOOST_TEST(runTool("alogavg", "file.log --noformat", d.path).out ==
             "1 358.263 357.331 358.952 0.683596\n2 288.832 287.762 289.645 0.790028\n");
}

BOOST_AUTO_TEST_CASE(alogcd_tallies_and_return_values) {
  ScratchDir d;
  std::ofstream(d.path / "cd.alog")
      << "%% LOGSTART 1\n10.0 ENCOUNTER d 16.9 \n69.149 COLLISION d 5.17 \n";
  const ToolResult cd = runTool("alogcd", "cd.alog --tfile=events.txt", d.path);
  BOOST_TEST(cd.code == 2);
  BOOST_TEST(cd.out.find("Collisions:  1  (avg 5.17 m)\nCollision Worst: 5.17\n") !=
             std::string::npos);
  BOOST_TEST(readFile(d.path / "events.txt") == "69.149,COLLISION,5.17\n");
  BOOST_TEST(runTool("alogcd", "cd.alog -t", d.path).out == "1/0/1\n");
  std::ofstream(d.path / "none.alog") << syntheticAlog(10);
  BOOST_TEST(runTool("alogcd", "none.alog -t", d.path).code == 3);
}

BOOST_AUTO_TEST_CASE(alogclip_batch_names_and_alogcat_refusal) {
  ScratchDir d;
  std::ofstream(d.path / "in.alog") << syntheticAlog(30);
  BOOST_TEST(runTool("alogclip", "in.alog 5 10 -b", d.path).code == 0);
  BOOST_TEST(readFile(d.path / "in_clip.alog") == runTool("alogclip", "in.alog 5 10", d.path).out);
  BOOST_TEST(runTool("alogcat", "in.alog --new=in_clip.alog", d.path).out ==
             "Output file [in_clip.alog] already exists. \n"
             "Use the --force option to force an overwite.\n");
}
