// Obstacle specs ("pts={..},label=..,duration=..") and the obstacle file of users guide
// 61.2.3: reading, writing, and the round trip between them.
#include <boost/test/unit_test.hpp>

#include "ObstacleFile.h"
#include "ObstacleSpec.h"

namespace {
// The Bo-Alpha obstacle file as the guide prints it (61.2.3).
const char* kBoAlpha =
    "# gen_obstacles --poly=30,-20:30,-140:120,-140:120,-20 --amt=5 --min_size=1 "
    "--max_size=6 --min_range=20 --meter\n"
    "region    = pts={30,-20:30,-140:120,-140:120,-20}\n"
    "min_range = 20\n"
    "min_size  = 6\n"
    "max_size  = 10\n"
    "poly = pts={107,-101:112,-106:112,-113:107,-118:100,-118:95,-113:95,-106:100,-101},"
    "label=ob_0\n"
    "poly = pts={50,-30:53,-33:53,-38:50,-42:45,-42:41,-38:41,-33:45,-30},label=ob_1\n"
    "poly = pts={82,-65:87,-70:87,-76:82,-81:76,-81:71,-76:71,-70:76,-65},label=ob_2\n"
    "poly = pts={59,-101:64,-105:64,-112:59,-116:53,-116:48,-112:48,-105:53,-101},label=ob_3\n"
    "poly = pts={107,-38:112,-43:112,-49:107,-54:100,-54:96,-49:96,-43:100,-38},label=ob_4\n";
}  // namespace

BOOST_AUTO_TEST_CASE(spec_reads_label_duration_and_vertices) {
  auto s = parseObstacleSpec(
      "pts={48,-77:52,-80:52,-86:48,-89:43,-89:39,-86:39,-80:43,-77},"
      "label=ob_4,duration=5");
  BOOST_REQUIRE(s);
  BOOST_TEST(s->label() == "ob_4");
  BOOST_TEST(s->duration == 5);
  BOOST_TEST(s->poly.size() == 8u);
  BOOST_TEST(s->spec() ==
             "pts={48,-77:52,-80:52,-86:48,-89:43,-89:39,-86:39,-80:43,-77},label=ob_4,"
             "duration=5");
}

BOOST_AUTO_TEST_CASE(spec_without_duration_lasts_forever_and_bad_specs_are_refused) {
  auto s = parseObstacleSpec("pts={0,0:10,0:10,10:0,10},label=box");
  BOOST_REQUIRE(s);
  BOOST_TEST(s->duration == -1);
  BOOST_TEST(s->spec() == "pts={0,0:10,0:10,10:0,10},label=box");
  BOOST_TEST(!parseObstacleSpec("label=none"));
  BOOST_TEST(!parseObstacleSpec("pts={0,0:10,0:10,10:0,10},label=b,duration=soon"));
  // Not convex: an obstacle must be.
  BOOST_TEST(!parseObstacleSpec("pts={0,0:10,0:5,2:10,10:0,10},label=dent"));
}

BOOST_AUTO_TEST_CASE(the_guides_bo_alpha_file_reads_whole) {
  const ObstacleFileResult r = parseObstacleFile(kBoAlpha);
  BOOST_TEST(r.errors.empty());
  const ObstacleField& f = r.field;
  BOOST_TEST(f.command ==
             "gen_obstacles --poly=30,-20:30,-140:120,-140:120,-20 --amt=5 "
             "--min_size=1 --max_size=6 --min_range=20 --meter");
  BOOST_TEST(f.region.size() == 4u);
  BOOST_TEST(f.min_range == 20);
  BOOST_TEST(f.min_size == 6);
  BOOST_TEST(f.max_size == 10);
  BOOST_REQUIRE(f.obstacles.size() == 5u);
  BOOST_TEST(f.obstacles[3].label() == "ob_3");
  BOOST_TEST(f.obstacles[3].poly.get_vx(0) == 59);
  BOOST_TEST(f.obstacles[3].poly.get_vy(0) == -101);
}

BOOST_AUTO_TEST_CASE(written_file_reads_back_to_the_same_field) {
  const ObstacleField f = parseObstacleFile(kBoAlpha).field;
  const std::string text = obstacleFileText(f);
  const ObstacleFileResult back = parseObstacleFile(text);
  BOOST_TEST(back.errors.empty());
  BOOST_TEST(back.field.command == f.command);
  BOOST_TEST(back.field.min_range == f.min_range);
  BOOST_TEST(back.field.max_size == f.max_size);
  BOOST_REQUIRE(back.field.obstacles.size() == f.obstacles.size());
  for (size_t i = 0; i < f.obstacles.size(); ++i)
    BOOST_TEST(back.field.obstacles[i].spec() == f.obstacles[i].spec());
  // Ours writes what the guide shows, line for line (aligned header, poly lines).
  BOOST_TEST(text == kBoAlpha);
}

BOOST_AUTO_TEST_CASE(bad_lines_are_reported_by_number_and_the_rest_kept) {
  const ObstacleFileResult r = parseObstacleFile(
      "region = pts={0,0:10,0:10,10:0,10}\n"
      "\n"
      "min_range = far\n"
      "poly = pts={1,1:2,1:2,2:1,2},label=a\n"
      "poly = pts={1,1},label=b\n"
      "wibble = 3\n");
  BOOST_REQUIRE(r.errors.size() == 3u);
  BOOST_TEST(r.errors[0].rfind("line 3:", 0) == 0);
  BOOST_TEST(r.errors[1].rfind("line 5:", 0) == 0);
  BOOST_TEST(r.errors[2].rfind("line 6:", 0) == 0);
  BOOST_TEST(r.field.obstacles.size() == 1u);
}
