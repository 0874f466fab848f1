// Golden tests for nsplug: the worked examples of essentials.md §2.7 and the rules of
// §2.1-§2.6, run through runNsplug() exactly as the program runs them.
#include <unistd.h>

#include <boost/test/unit_test.hpp>
#include <deque>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>

#include "MBUtils.h"
#include "NsplugTool.h"

namespace fs = std::filesystem;

namespace {

// Each test runs in its own temporary folder, because nsplug resolves includes relative
// to the working directory.
struct TempDir {
  fs::path old = fs::current_path();
  fs::path dir;
  TempDir() {
    std::string tmpl = (fs::temp_directory_path() / "nsplug_test_XXXXXX").string();
    dir = mkdtemp(tmpl.data());
    fs::current_path(dir);
  }
  ~TempDir() {
    fs::current_path(old);
    std::error_code ec;
    fs::remove_all(dir, ec);
  }
};

void write(const std::string& path, const std::string& text) {
  if (fs::path(path).has_parent_path()) fs::create_directories(fs::path(path).parent_path());
  std::ofstream(path, std::ios::binary) << text;
}

std::string read(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

struct Run {
  int status = 0;
  std::string out;  // everything printed
};

Run nsplug(const std::vector<std::string>& args, std::deque<int> keys = {}) {
  std::ostringstream out;
  auto key = [&keys]() {
    if (keys.empty()) return -1;
    int k = keys.front();
    keys.pop_front();
    return k;
  };
  int status = runNsplug(args, {out, key, false});
  return {status, out.str()};
}

const char* kEx2 = R"(ProcessConfig = ANTLER
{
  Run = MOOSDB @ NewConsole = false
#ifdef XMODE SIM
  Run = uSimMarineV22 @ NewConsole = false
#elseifdef XMODE M300
  Run = iM300 @ NewConsole = false
#else
  Run = iUnknownSensor @ NewConsole = false
#endif
#ifndef NOGUI
  Run = pMarineViewer @ NewConsole = false
#endif
}
)";

const char* kEx3 = R"(#ifdef VNAME abe || VNAME ben
speed = 1.2
#endif
#ifdef VNAME abe && MODE survey
pattern = lawnmower
#endif
#ifdef SPD
spd_set = $(SPD)
#endif
#ifndef ORDERS RETURN
no_orders_no_return = true
#endif
)";

const char* kEx8 =
    "#undef X\n# plain hash line $(A)\n#!/bin/bash\n#ifdef\nin_empty_ifdef\n#endif\n"
    "#ifndef\nin_empty_ifndef\n#endif\n\t#ifdef\tA\ttabbed\n#endif\n#ifdef A\n#else\n"
    "else_branch\n#endif\n";

}  // namespace

BOOST_AUTO_TEST_CASE(ex1_values_defaults_upper_casing) {
  TempDir t;
  write("ex1.moos", R"(ServerHost   = localhost
ServerPort   = $(MOOS_PORT=9000)
Community    = $(VNAME)
MOOSTimeWarp = $(WARP:=1)

ProcessConfig = pLogger
{
  File  = LOG_%(VNAME)
  Color = $(COLOR=yellow)
}
)");
  Run r = nsplug({"ex1.moos", "targ1.moos", "-f", "VNAME=abe", "WARP="});
  BOOST_CHECK_EQUAL(r.status, 0);
  BOOST_CHECK_EQUAL(r.out, "");
  BOOST_CHECK_EQUAL(read("targ1.moos"), R"(ServerHost   = localhost
ServerPort   = 9000
Community    = abe
MOOSTimeWarp = 1

ProcessConfig = pLogger
{
  File  = LOG_ABE
  Color = yellow
}

)");
}

BOOST_AUTO_TEST_CASE(ex2_ifdef_elseifdef_else_ifndef) {
  TempDir t;
  write("ex2.moos", kEx2);
  auto body = [](const std::string& runs) {
    return "ProcessConfig = ANTLER\n{\n  Run = MOOSDB @ NewConsole = false\n" + runs + "}\n\n";
  };
  BOOST_CHECK_EQUAL(nsplug({"ex2.moos", "t.moos", "-f", "XMODE=SIM"}).status, 0);
  BOOST_CHECK_EQUAL(read("t.moos"), body("  Run = uSimMarineV22 @ NewConsole = false\n"
                                         "  Run = pMarineViewer @ NewConsole = false\n"));
  BOOST_CHECK_EQUAL(nsplug({"ex2.moos", "t.moos", "-f", "XMODE=M300", "NOGUI"}).status, 0);
  BOOST_CHECK_EQUAL(read("t.moos"), body("  Run = iM300 @ NewConsole = false\n"));
  BOOST_CHECK_EQUAL(nsplug({"ex2.moos", "t.moos", "-f"}).status, 0);
  BOOST_CHECK_EQUAL(read("t.moos"), body("  Run = iUnknownSensor @ NewConsole = false\n"
                                         "  Run = pMarineViewer @ NewConsole = false\n"));
}

BOOST_AUTO_TEST_CASE(ex3_disjunction_conjunction_multi_ifndef_empty_macros) {
  TempDir t;
  write("ex3.bhv", kEx3);
  const std::string three = "speed = 1.2\npattern = lawnmower\nno_orders_no_return = true\n\n";
  BOOST_CHECK_EQUAL(nsplug({"ex3.bhv", "t.bhv", "-f", "VNAME=abe", "MODE=survey", "SPD="}).status,
                    0);
  BOOST_CHECK_EQUAL(read("t.bhv"), three);
  BOOST_CHECK_EQUAL(nsplug({"ex3.bhv", "t.bhv", "-f", "VNAME=cal", "RETURN=true"}).status, 0);
  BOOST_CHECK_EQUAL(read("t.bhv"), "\n");
  BOOST_CHECK_EQUAL(nsplug({"ex3.bhv", "t.bhv", "-f", "VNAME=abe"}).status, 0);
  BOOST_CHECK_EQUAL(read("t.bhv"), three);
}

BOOST_AUTO_TEST_CASE(ex4_tagged_includes_and_path) {
  TempDir t;
  write("plugs/plug_common.moos", R"(<tag><origin_warp>
MOOSTimeWarp = $(WARP)
LatOrigin    = 43.825300
LongOrigin   = -70.330400
<tag><pShare>
ProcessConfig = pShare
{
  input = route = localhost:$(PSHARE_PORT)
}
)");
  write("ex4.moos", R"(Community = $(VNAME)
#include plug_common.moos <origin_warp>
#include "plug_common.moos" <pShare>
// end of file
)");
  Run r = nsplug(
      {"ex4.moos", "t4.moos", "-f", "--path=plugs", "VNAME=abe", "WARP=10", "PSHARE_PORT=9201"});
  BOOST_CHECK_EQUAL(r.status, 0);
  BOOST_CHECK_EQUAL(r.out, "");
  BOOST_CHECK_EQUAL(read("t4.moos"), R"(Community = abe
MOOSTimeWarp = 10
LatOrigin    = 43.825300
LongOrigin   = -70.330400
ProcessConfig = pShare
{
  input = route = localhost:9201
}

// end of file

)");
  r = nsplug({"ex4.moos", "t4b.moos", "-f", "VNAME=abe", "WARP=10", "PSHARE_PORT=9201"});
  BOOST_CHECK_EQUAL(r.status, 1);
  BOOST_CHECK_EQUAL(r.out,
                    "#  Error in file ex4.moos line:2\n"
                    "#  The #include file \"plug_common.moos\" not found.\n"
                    "#  Aborting without writing the new file.\n");
  BOOST_CHECK(!fs::exists("t4b.moos"));
}

BOOST_AUTO_TEST_CASE(ex5_undefined_macros_default_lenient_strict) {
  TempDir t;
  write("ex5.moos", R"(ServerPort = $(PORT)
Community  = $(VNAME)  // host $(HOSTX)
// note: $(NOT_EXPANDED) in a comment line
)");
  const std::string warning =
      "Warning: The following line of ex5.moos  (creating t5.moos)\n"
      "  may contain an undefined macro on Line: 2\n"
      "> Community  = abe  // host $(HOSTX)\n";
  Run r = nsplug({"ex5.moos", "t5.moos", "-f", "PORT=9001", "VNAME=abe"});
  BOOST_CHECK_EQUAL(r.status, 0);
  BOOST_CHECK_EQUAL(r.out, warning);
  BOOST_CHECK_EQUAL(read("t5.moos"),
                    "ServerPort = 9001\nCommunity  = $(VNAME)  // host $(HOSTX)\n"
                    "// note: $(NOT_EXPANDED) in a comment line\n\n");

  r = nsplug({"ex5.moos", "t5.moos", "-f", "-l", "PORT=9001", "VNAME=abe"});
  BOOST_CHECK_EQUAL(r.status, 0);
  BOOST_CHECK_EQUAL(r.out, warning);
  BOOST_CHECK_EQUAL(read("t5.moos"),
                    "ServerPort = 9001\nCommunity  = abe  // host $(HOSTX)\n"
                    "// note: $(NOT_EXPANDED) in a comment line\n\n");

  r = nsplug({"ex5.moos", "t5s.moos", "-f", "--strict", "PORT=9001", "VNAME=abe"});
  BOOST_CHECK_EQUAL(r.status, 1);
  BOOST_CHECK_EQUAL(r.out,
                    "Warning: The following line of ex5.moos  (creating t5s.moos)\n"
                    "  may contain an undefined macro on Line: 2\n"
                    "> Community  = abe  // host $(HOSTX)\n");
  BOOST_CHECK(!fs::exists("t5s.moos"));
}

BOOST_AUTO_TEST_CASE(ex6_define_late_binding_redefinition_include_macro) {
  TempDir t;
  write("inc_a.txt", "included_line = yes\n");
  write("ex6.moos", R"(#define BASE 90
#define $(PORT) $(BASE)01
#define SHORE_IP 10.0.0.5
ServerPort = $(PORT)
#define BASE 80
route = $(SHORE_IP):$(PORT)
#define FLAG
flag=[$(FLAG)]
#include $(INCFILE)
)");
  Run r = nsplug({"ex6.moos", "t6.moos", "-f", "INCFILE=inc_a.txt"});
  BOOST_CHECK_EQUAL(r.status, 0);
  BOOST_CHECK_EQUAL(
      r.out, "Warning: \"BASE\" redefined from \"90\" to \"80\". Line #5 in file: ex6.moos\n");
  BOOST_CHECK_EQUAL(read("t6.moos"),
                    "ServerPort = 9001\nroute = 10.0.0.5:8001\nflag=[]\nincluded_line = yes\n\n\n");
}

BOOST_AUTO_TEST_CASE(ex7_macro_file_and_precedence_of_define) {
  TempDir t;
  write("abe.def",
        "// macros for abe\nVNAME   = abe\nCOLOR   = \"dark green\"\nPORT    = $(BASE)1\n");
  write("ex7.moos",
        "name=$(VNAME) color=$(COLOR) port=$(PORT)\n#define VNAME ben\nname2=$(VNAME)\n");
  const std::string expected = "name=abe color=dark green port=9001\nname2=ben\n\n";
  const std::string redefined =
      "Warning: \"VNAME\" redefined from \"abe\" to \"ben\". Line #2 in file: ex7.moos\n";
  Run r = nsplug({"ex7.moos", "t7.moos", "-f", "BASE=900", "--macros=abe.def"});
  BOOST_CHECK_EQUAL(r.status, 0);
  BOOST_CHECK_EQUAL(r.out, redefined);
  BOOST_CHECK_EQUAL(read("t7.moos"), expected);

  r = nsplug({"ex7.moos", "t7.moos", "-f", "--macros=abe.def", "BASE=900"});
  BOOST_CHECK_EQUAL(r.status, 0);
  BOOST_CHECK_EQUAL(r.out,
                    "Warning: The following line of ex7.moos  (creating t7.moos)\n"
                    "  may contain an undefined macro on Line: 0\n"
                    "> $(BASE)1\n" +
                        redefined);
  BOOST_CHECK_EQUAL(read("t7.moos"), expected);
}

BOOST_AUTO_TEST_CASE(macro_file_rejects_bad_lines_and_conflicts) {
  TempDir t;
  write("m.def", "# comment\n\nA = 1\n = 2\nB =\nVNAME = other\nC = 3\n");
  write("in.moos", "$(A) $(C) $(VNAME)\n");
  Run r = nsplug({"in.moos", "out.moos", "-f", "VNAME=abe", "--macros=m.def", "--macros=nope.def"});
  BOOST_CHECK_EQUAL(r.status, 0);
  BOOST_CHECK_EQUAL(r.out,
                    "Err in macro file around line 3Line:[ = 2]\n"
                    "Err in macro file around line 4Line:[B =]\n"
                    "Err in macro file around line 5Line:[VNAME = other]\n");
  BOOST_CHECK_EQUAL(read("out.moos"), "1 3 abe\n\n");
}

BOOST_AUTO_TEST_CASE(ex8_non_directive_hash_lines_tabs_else_skipping) {
  TempDir t;
  write("ex8.moos", kEx8);
  Run r = nsplug({"ex8.moos", "t8.moos", "-f", "A=1"});
  BOOST_CHECK_EQUAL(r.status, 0);
  BOOST_CHECK_EQUAL(read("t8.moos"), "#undef X\n# plain hash line 1\n#!/bin/bash\n\n");

  std::string bad = kEx8;
  bad.insert(bad.rfind("#endif"), "#elseifdef B\n");
  write("ex8b.moos", bad);
  r = nsplug({"ex8b.moos", "t8b.moos", "-f", "A=1"});
  BOOST_CHECK_EQUAL(r.status, 1);
  BOOST_CHECK_EQUAL(r.out,
                    "#  Error in file ex8b.moos line:15\n#  Dangling #elseifdef\n"
                    "#  Aborting without writing the new file.\n");
  BOOST_CHECK(!fs::exists("t8b.moos"));
}

BOOST_AUTO_TEST_CASE(macro_result_table) {
  TempDir t;
  write("m.moos", "$(N)|%(N)|$(N=dv)|$(N:=dv)|%(N=dv)|%(N:=dv)\n");
  auto row = [](std::vector<std::string> args) {
    std::vector<std::string> all{"m.moos", "o.moos", "-f", "-l"};
    all.insert(all.end(), args.begin(), args.end());
    nsplug(all);
    return read("o.moos");
  };
  BOOST_CHECK_EQUAL(row({}), "$(N)|%(N)|dv|dv|DV|DV\n\n");
  BOOST_CHECK_EQUAL(row({"N="}), "|||dv||DV\n\n");
  BOOST_CHECK_EQUAL(row({"N"}), "|||dv||DV\n\n");
  BOOST_CHECK_EQUAL(row({"N=abe"}), "abe|ABE|abe|abe|ABE|ABE\n\n");
}

BOOST_AUTO_TEST_CASE(mixed_logic_warns_or_aborts_with_strict) {
  TempDir t;
  write("m.moos", "#ifdef A || B && C\nx\n#endif\ny\n");
  const std::string head =
      "Warning: The following line of m.moos  (creating o.moos)\n"
      "  contains a mixed-logic #ifdef on line: 1\n> #ifdef A || B && C\n";
  Run r = nsplug({"m.moos", "o.moos", "-f", "A"});
  BOOST_CHECK_EQUAL(r.status, 0);
  BOOST_CHECK_EQUAL(r.out, head + "Since strict==false, this line simply evaluates to false.\n");
  BOOST_CHECK_EQUAL(read("o.moos"), "y\n\n");
  r = nsplug({"m.moos", "o2.moos", "-f", "-s", "A"});
  BOOST_CHECK_EQUAL(r.status, 1);
  BOOST_CHECK_EQUAL(
      r.out, findReplace(head, "o.moos", "o2.moos") + "Since strict==true, exiting now...\n");
  BOOST_CHECK(!fs::exists("o2.moos"));
}

BOOST_AUTO_TEST_CASE(nesting_and_state_transitions) {
  TempDir t;
  write("n.moos", R"(#ifdef A
a
  #ifdef B
  ab
  #elseifdef C
  ac
  #else
  a_not_bc
  #endif
#elseifdef B
b_only
#elseifdef C
c_wins_only_if_nothing_before
#else
none
  #ifdef X
  skipped_even_if_x
  #endif
#endif
#ifndef A
not_a
#else
a_again
#endif
)");
  auto run = [](std::vector<std::string> defs) {
    std::vector<std::string> all{"n.moos", "o.moos", "-f"};
    all.insert(all.end(), defs.begin(), defs.end());
    BOOST_CHECK_EQUAL(nsplug(all).status, 0);
    return read("o.moos");
  };
  BOOST_CHECK_EQUAL(run({"A", "B"}), "a\n  ab\na_again\n\n");
  BOOST_CHECK_EQUAL(run({"A", "C"}), "a\n  ac\na_again\n\n");
  BOOST_CHECK_EQUAL(run({"A"}), "a\n  a_not_bc\na_again\n\n");
  BOOST_CHECK_EQUAL(run({"B", "C"}), "b_only\nnot_a\n\n");
  BOOST_CHECK_EQUAL(run({"C"}), "c_wins_only_if_nothing_before\nnot_a\n\n");
  BOOST_CHECK_EQUAL(run({"X"}), "none\n  skipped_even_if_x\nnot_a\n\n");
  BOOST_CHECK_EQUAL(run({}), "none\nnot_a\n\n");
}

BOOST_AUTO_TEST_CASE(defines_and_includes_are_ignored_while_skipping) {
  TempDir t;
  write("s.moos", "#ifdef NO\n#define X 1\n#include missing.moos\n#endif\nx=$(X=unset)\n");
  Run r = nsplug({"s.moos", "o.moos", "-f"});
  BOOST_CHECK_EQUAL(r.status, 0);
  BOOST_CHECK_EQUAL(read("o.moos"), "x=unset\n\n");
}

BOOST_AUTO_TEST_CASE(include_shares_macros_and_the_conditional_stack) {
  TempDir t;
  write("opens.moos", "#define FROM_INC yes\n#ifdef NOPE\n");
  write("top.moos",
        "#include opens.moos\nhidden\n#endif\nseen=$(FROM_INC)\n#ifdef A\nopen at end\n");
  Run r = nsplug({"top.moos", "o.moos", "-f", "A"});
  BOOST_CHECK_EQUAL(r.status, 0);
  BOOST_CHECK_EQUAL(read("o.moos"), "seen=yes\nopen at end\n\n");
}

BOOST_AUTO_TEST_CASE(errors_in_included_files_name_the_chain) {
  TempDir t;
  write("inner.moos", "ok\n#else\n");
  write("middle.moos", "#include inner.moos\n");
  write("top.moos", "line\n#include middle.moos\n");
  Run r = nsplug({"top.moos", "o.moos", "-f"});
  BOOST_CHECK_EQUAL(r.status, 1);
  BOOST_CHECK_EQUAL(r.out,
                    "#  Error in file ./inner.moos line:2\n#  Dangling #else\n"
                    "#  (Included from file ./middle.moos)\n#  (Included from file top.moos)\n"
                    "#  Aborting without writing the new file.\n");
  BOOST_CHECK(!fs::exists("o.moos"));
}

BOOST_AUTO_TEST_CASE(directive_errors) {
  TempDir t;
  auto error = [](const std::string& text) {
    write("e.moos", text);
    Run r = nsplug({"e.moos", "o.moos", "-f"});
    BOOST_CHECK_EQUAL(r.status, 1);
    BOOST_CHECK(!fs::exists("o.moos"));
    return r.out;
  };
  const std::string tail = "#  Aborting without writing the new file.\n";
  BOOST_CHECK_EQUAL(error("a\n#else\n"),
                    "#  Error in file e.moos line:2\n#  Dangling #else\n" + tail);
  BOOST_CHECK_EQUAL(error("#elseifdef A\n"),
                    "#  Error in file e.moos line:1\n#  Dangling #elseifdef\n" + tail);
  BOOST_CHECK_EQUAL(error("#ifndef A\n#elseifdef B\n#endif\n"),
                    "#  Error in file e.moos line:2\n#  Dangling #elseifdef\n" + tail);
  BOOST_CHECK_EQUAL(error("#ifdef A\n#else\n#elseifdef B\n#endif\n"),
                    "#  Error in file e.moos line:3\n#  Dangling #elseifdef\n" + tail);
  BOOST_CHECK_EQUAL(
      error("\n\n#endif\n"),
      "#  Error in file e.moos line:3\n#  #endif detected with no open #ifdef or #ifndef\n" + tail);
  BOOST_CHECK_EQUAL(
      error("#define   \n"),
      "#  Error in file e.moos line:1\n#  A #define line must have an argument\n" + tail);
}

BOOST_AUTO_TEST_CASE(self_include_is_an_error_not_a_crash) {
  TempDir t;
  write("loop.moos", "x\n#include loop.moos\n");
  Run r = nsplug({"loop.moos", "o.moos", "-f"});
  BOOST_CHECK_EQUAL(r.status, 1);
  BOOST_CHECK(r.out.find("nested more than 64 deep") != std::string::npos);
  BOOST_CHECK(!fs::exists("o.moos"));
}

BOOST_AUTO_TEST_CASE(include_search_is_relative_to_the_working_directory) {
  TempDir t;
  write("sub/a.moos", "#include b.moos\n");
  write("sub/b.moos", "in_sub_b\n");
  write("b.moos", "in_top_b\n");
  write("top.moos", "#include sub/a.moos\n");
  BOOST_CHECK_EQUAL(nsplug({"top.moos", "o.moos", "-f"}).status, 0);
  // b.moos, sub/a.moos and top.moos each add their final empty line.
  BOOST_CHECK_EQUAL(read("o.moos"), "in_top_b\n\n\n\n");

  std::string abs = (fs::current_path() / "b.moos").string();
  write("abs.moos", "#include " + abs + "\n");
  BOOST_CHECK_EQUAL(nsplug({"abs.moos", "o.moos", "-f"}).status, 1);
  BOOST_CHECK_EQUAL(nsplug({"abs.moos", "o.moos", "-f", "--path=/"}).status, 0);
  BOOST_CHECK_EQUAL(read("o.moos"), "in_top_b\n\n\n");
}

BOOST_AUTO_TEST_CASE(path_options) {
  TempDir t;
  write("d1/x.moos", "x1\n");
  write("d2/y.moos", "y2\n");
  write("d3/z.moos", "z3\n");
  write("top.moos", "#include x.moos\n#include \"y.moos\"\n#include z.moos\n$(d3)\n");
  Run r = nsplug({"top.moos", "o.moos", "-f", "--path= d1 : d2", "-p", "d3"});
  BOOST_CHECK_EQUAL(r.status, 0);
  // `-p DIR` leaves DIR to be read again: here it also defines the macro d3.
  BOOST_CHECK_EQUAL(read("o.moos"), "x1\n\ny2\n\nz3\n\n\n\n");
}

BOOST_AUTO_TEST_CASE(tagged_sections) {
  TempDir t;
  write("other.moos", "OTHER");
  write("p.moos",
        "before\n<tag><one>\n1a $(V)\n#include other.moos\n  #define X y\n<tag>two\n2a\n"
        "<tag><one>\n1b\n");
  write("top.moos",
        "#include p.moos <one>\n#include p.moos <two>\nx=$(X=unset)\n#include p.moos\n"
        "x=$(X=unset)\n");
  Run r = nsplug({"top.moos", "o.moos", "-f", "V=v"});
  BOOST_CHECK_EQUAL(r.status, 0);
  BOOST_CHECK_EQUAL(r.out, "");
  // Inside a tagged section `#` lines are dropped; a plain include runs them.
  BOOST_CHECK_EQUAL(read("o.moos"),
                    "1a v\n1b\n\n"
                    "2a\n"
                    "x=unset\n"
                    "before\n1a v\nOTHER\n2a\n1b\n\n"
                    "x=y\n\n");

  r = nsplug({"p.moos", "o2.moos", "-f", "--tag=two"});
  BOOST_CHECK_EQUAL(r.status, 0);
  BOOST_CHECK_EQUAL(read("o2.moos"), "2a\n");
}

BOOST_AUTO_TEST_CASE(command_line_rules) {
  TempDir t;
  write("in.moos", "v=$(V)\n");
  Run r = nsplug({"-f", "in.moos", "out.moos"});
  BOOST_CHECK_EQUAL(r.status, 1);
  BOOST_CHECK_EQUAL(r.out, "Aborted: An input file must be provided.\n");
  r = nsplug({});
  BOOST_CHECK_EQUAL(r.out, "Aborted: An input file must be provided.\n");
  r = nsplug({"in.moos"});
  BOOST_CHECK_EQUAL(r.status, 1);
  BOOST_CHECK_EQUAL(r.out, "Aborted: An output file must be provided\n");
  r = nsplug({"missing.moos", "out.moos"});
  BOOST_CHECK_EQUAL(r.status, 1);
  BOOST_CHECK_EQUAL(r.out, "Aborted: missing.moos cannot be opened. \n");
  for (const char* flag : {"-v", "--version", "-h", "--help", "-m", "--manual"}) {
    r = nsplug({flag, "whatever"});
    BOOST_CHECK_EQUAL(r.status, 0);
    BOOST_CHECK(!r.out.empty());
  }
  // Later definitions replace earlier ones; values are trimmed.
  r = nsplug({"in.moos", "out.moos", "V=1", " V = 2 "});
  BOOST_CHECK_EQUAL(r.status, 0);
  BOOST_CHECK_EQUAL(r.out, "...successfully completed\n");
  BOOST_CHECK_EQUAL(read("out.moos"), "v=2\n\n");
}

BOOST_AUTO_TEST_CASE(terminal_and_xfile) {
  TempDir t;
  write("in.moos", "plain\n");
  write("in.moosx", "x version\n");
  Run r = nsplug({"in.moos", "never.moos", "-t"});
  BOOST_CHECK_EQUAL(r.status, 0);
  BOOST_CHECK_EQUAL(r.out, "plain\n\n");
  BOOST_CHECK(!fs::exists("never.moos"));
  r = nsplug({"in.moos", "never.moos", "-t", "-x"});
  BOOST_CHECK_EQUAL(r.out, "Looking for:in.moosx\nx version\n\n");
  write("only.moos", "only\n");
  r = nsplug({"only.moos", "never.moos", "--terminal", "--xfile"});
  BOOST_CHECK_EQUAL(r.out, "Looking for:only.moosx\nonly\n\n");
}

BOOST_AUTO_TEST_CASE(existing_output_asks_before_replacing) {
  TempDir t;
  write("in.moos", "new\n");
  write("out.moos", "old\n");
  const std::string ask = "Warning: File out.moos already exists. Replace? (y/N)\n";
  Run r = nsplug({"in.moos", "out.moos"}, {'n'});
  BOOST_CHECK_EQUAL(r.status, 0);
  BOOST_CHECK_EQUAL(r.out, ask + "Aborted: The file out.moos will not be created\n");
  BOOST_CHECK_EQUAL(read("out.moos"), "old\n");
  r = nsplug({"in.moos", "out.moos"});  // no terminal: declines instead of asking forever
  BOOST_CHECK_EQUAL(r.out, ask + "Aborted: The file out.moos will not be created\n");
  r = nsplug({"in.moos", "out.moos"}, {'q', 'y'});
  BOOST_CHECK_EQUAL(r.status, 0);
  BOOST_CHECK_EQUAL(r.out, ask + ask + "...successfully completed\n");
  BOOST_CHECK_EQUAL(read("out.moos"), "new\n\n");
}

BOOST_AUTO_TEST_CASE(unwritable_output) {
  TempDir t;
  write("in.moos", "new\n");
  Run r = nsplug({"in.moos", "no/such/dir/out.moos", "-f"});
  BOOST_CHECK_EQUAL(r.status, 0);
  BOOST_CHECK_EQUAL(r.out, "Aborted: The file [no/such/dir/out.moos] cannot be written to\n");
}

BOOST_AUTO_TEST_CASE(interactive_undefined_macro) {
  TempDir t;
  write("in.moos", "a=$(A)\nb=$(B)\n");
  const std::string warn1 =
      "Warning: The following line of in.moos  (creating o.moos)\n"
      "  may contain an undefined macro on Line: 1\n> a=$(A)\nContinue? [Y/n]\n";
  Run r = nsplug({"in.moos", "o.moos", "-f", "-i"}, {'n'});
  BOOST_CHECK_EQUAL(r.status, 1);
  BOOST_CHECK_EQUAL(r.out, warn1);
  BOOST_CHECK(!fs::exists("o.moos"));
  r = nsplug({"in.moos", "o.moos", "-f", "-i"}, {'x', '\n'});
  BOOST_CHECK_EQUAL(r.status, 0);
  BOOST_CHECK_EQUAL(read("o.moos"), "a=$(A)\nb=$(B)\n\n");
  r = nsplug({"in.moos", "o2.moos", "-f", "-I"}, {'x'});
  BOOST_CHECK_EQUAL(r.status, 1);
  BOOST_CHECK(!fs::exists("o2.moos"));
}

BOOST_AUTO_TEST_CASE(crlf_and_files_without_final_newline) {
  TempDir t;
  write("in.moos", "a=$(A)\r\nlast");
  BOOST_CHECK_EQUAL(nsplug({"in.moos", "o.moos", "-f", "A=1"}).status, 0);
  BOOST_CHECK_EQUAL(read("o.moos"), "a=1\r\nlast\n");
  write("empty.moos", "");
  BOOST_CHECK_EQUAL(nsplug({"empty.moos", "o.moos", "-f"}).status, 0);
  BOOST_CHECK_EQUAL(read("o.moos"), "\n");
}

// Templates assembled at random from directive and macro fragments: whatever the mix,
// nsplug returns 0 or 1 and never crashes or hangs.
BOOST_AUTO_TEST_CASE(random_templates_never_crash) {
  TempDir t;
  const std::vector<std::string> pieces = {"#ifdef A",
                                           "#ifdef A || B && C",
                                           "#elseifdef B",
                                           "#else",
                                           "#endif",
                                           "#ifndef A B",
                                           "#define A",
                                           "#define B $(A)$(A)",
                                           "#define",
                                           "#include r.moos",
                                           "#include r.moos <t>",
                                           "#include nope.moos",
                                           "<tag><t>",
                                           "$(A",
                                           "$(A=$(B))",
                                           "%(B:=x)",
                                           "x = $(A) %(B)",
                                           "// $(Z)",
                                           "\t#ifdef\tA",
                                           "$(",
                                           ")",
                                           "#",
                                           ""};
  std::mt19937 random(12345);
  for (int round = 0; round < 300; ++round) {
    std::string text;
    int lines = static_cast<int>(random() % 12);
    for (int i = 0; i < lines; ++i) text += pieces[random() % pieces.size()] + "\n";
    write("r.moos", text);
    Run r = nsplug({"r.moos", "o.moos", "-f", round % 2 ? "A=1" : "B", round % 3 ? "-l" : "-s"});
    BOOST_CHECK_MESSAGE(r.status == 0 || r.status == 1, "status " << r.status << " for\n" << text);
  }
}
