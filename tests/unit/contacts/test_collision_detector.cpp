// uFldCollisionDetect's logic (guide ch. 97): encounters rated at the moment the range
// between two vehicles starts to open, by their CPA; flags with $V1/$V2/$UP_V1/$IDX/$CPA,
// UCD_REPORT, per-vehicle counts, groups, and the range order enforced.
#include <boost/test/unit_test.hpp>
#include <cmath>
#include <iomanip>
#include <sstream>

#include "CollisionDetector.h"
#include "MOOSGeodesy.h"

namespace {

std::vector<Posting> of(const Postings& posts, const std::string& var) {
  std::vector<Posting> out;
  for (const auto& p : posts)
    if (p.var == var) out.push_back(p);
  return out;
}

std::string report(const std::string& name, double x, double y, double hdg, double spd, double t,
                   const std::string& group = "") {
  std::string r = "NAME=" + name + ",X=" + std::to_string(x) + ",Y=" + std::to_string(y) +
                  ",SPD=" + std::to_string(spd) + ",HDG=" + std::to_string(hdg) +
                  ",TIME=" + std::to_string(t);
  if (!group.empty()) r += ",GROUP=" + group;
  return r;
}

// abe east-bound along y=0 and ben west-bound along y=offset, both at 2 m/s, meeting at
// x=0 at t=50; reported every half second. Returns everything posted.
Postings pass(CollisionDetector& d, double offset, double t_end = 100) {
  Postings all;
  for (double t = 0; t <= t_end; t += 0.5) {
    d.handleNodeReport(report("abe", -100 + 2 * t, 0, 90, 2, t), t);
    d.handleNodeReport(report("ben", 100 - 2 * t, offset, 270, 2, t), t);
    for (auto& p : d.iterate(t, true)) all.push_back(p);
  }
  return all;
}

}  // namespace

BOOST_AUTO_TEST_CASE(a_pass_at_ten_metres_is_one_encounter) {
  CollisionDetector d;
  d.settings().encounter_flags.push_back(*MissionFlag::parse("ENCOUNTER = $CPA"));
  d.settings().near_miss_flags.push_back(*MissionFlag::parse("NEAR_MISS_$UP_V1 = $CPA"));
  const Postings posts = pass(d, 10);
  const auto enc = of(posts, "ENCOUNTER");
  BOOST_REQUIRE_EQUAL(enc.size(), 1u);
  BOOST_CHECK(enc[0].is_double);
  BOOST_CHECK_CLOSE(enc[0].dval, 10, 0.5);
  BOOST_CHECK(of(posts, "NEAR_MISS_ABE").empty());
  BOOST_CHECK(of(posts, "UCD_REPORT").empty());  // only near misses and collisions
  BOOST_CHECK_EQUAL(d.totals().encounters, 1u);
  BOOST_CHECK_EQUAL(d.perVehicle().at("ben").encounters, 1u);
  BOOST_REQUIRE_EQUAL(d.encounters().size(), 1u);
  BOOST_CHECK_EQUAL(d.encounters()[0].v1, "abe");
  BOOST_CHECK_EQUAL(d.encounters()[0].rank, "encounter");
  BOOST_CHECK_CLOSE(d.encounters()[0].time, 50, 5);  // rated once opened by kHysteresis
  BOOST_CHECK_CLOSE(d.closestEver(), 10, 0.5);
  BOOST_CHECK_EQUAL(of(posts, "VIEW_RANGE_PULSE").size(), 1u);
  BOOST_CHECK_EQUAL(of(posts, "ENCOUNTER_TOTAL").back().dval, 1);
}

BOOST_AUTO_TEST_CASE(near_misses_and_collisions_by_cpa) {
  CollisionDetector d;
  d.settings().near_miss_flags.push_back(
      *MissionFlag::parse("NEAR_MISS = vname1=$V1,vname2=$V2,cpa=$CPA"));
  d.settings().collision_flags.push_back(
      *MissionFlag::parse("CRITICAL = collision between $UP_V1 and $UP_V2"));
  Postings posts = pass(d, 5);
  BOOST_REQUIRE_EQUAL(of(posts, "NEAR_MISS").size(), 1u);
  BOOST_CHECK_EQUAL(of(posts, "NEAR_MISS")[0].sval, "vname1=abe,vname2=ben,cpa=5");
  BOOST_CHECK_EQUAL(of(posts, "UCD_REPORT")[0].sval, "cpa=5,vname1=abe,vname2=ben,rank=near_miss");
  CollisionDetector c;
  c.settings().collision_flags = d.settings().collision_flags;
  posts = pass(c, 1.2);
  BOOST_REQUIRE_EQUAL(of(posts, "CRITICAL").size(), 1u);
  BOOST_CHECK_EQUAL(of(posts, "CRITICAL")[0].sval, "collision between ABE and BEN");
  // A collision counts as an encounter, not also as a near miss.
  BOOST_CHECK_EQUAL(c.totals().collisions, 1u);
  BOOST_CHECK_EQUAL(c.totals().near_misses, 0u);
  BOOST_CHECK_EQUAL(c.totals().encounters, 1u);
  BOOST_CHECK_EQUAL(of(posts, "COLLISION_TOTAL").back().dval, 1);
}

BOOST_AUTO_TEST_CASE(far_passes_are_not_encounters_and_inactive_means_silent) {
  CollisionDetector d;
  pass(d, 30);
  BOOST_CHECK_EQUAL(d.totals().encounters, 0u);
  CollisionDetector quiet;
  for (double t = 0; t <= 100; t += 0.5) {
    quiet.handleNodeReport(report("abe", -100 + 2 * t, 0, 90, 2, t), t);
    quiet.handleNodeReport(report("ben", 100 - 2 * t, 2, 270, 2, t), t);
    BOOST_CHECK(quiet.iterate(t, false).size() <= 1u);  // the closest-ever range only
  }
  BOOST_CHECK_EQUAL(quiet.totals().encounters, 0u);
}

BOOST_AUTO_TEST_CASE(ignore_and_reject_groups) {
  CollisionDetector both;
  both.settings().ignore_groups = {"commercial"};
  Postings all;
  for (double t = 0; t <= 100; t += 0.5) {
    both.handleNodeReport(report("abe", -100 + 2 * t, 0, 90, 2, t, "commercial"), t);
    both.handleNodeReport(report("ben", 100 - 2 * t, 2, 270, 2, t, "commercial"), t);
    both.iterate(t, true);
  }
  BOOST_CHECK_EQUAL(both.totals().encounters, 0u);  // both in an ignore group
  CollisionDetector rejected;
  rejected.settings().reject_groups = {"sailing"};
  for (double t = 0; t <= 100; t += 0.5) {
    rejected.handleNodeReport(report("abe", -100 + 2 * t, 0, 90, 2, t), t);
    rejected.handleNodeReport(report("ben", 100 - 2 * t, 2, 270, 2, t, "sailing"), t);
    rejected.iterate(t, true);
  }
  BOOST_CHECK_EQUAL(rejected.totals().encounters, 0u);
  BOOST_CHECK_EQUAL(rejected.closestEver(), -1);
}

BOOST_AUTO_TEST_CASE(range_order_is_enforced_with_warnings) {
  CollisionDetector d;
  d.settings().encounter_range = 4;
  d.settings().near_miss_range = 2;
  d.settings().collision_range = 3;
  const auto warnings = d.enforceRangeOrder();
  BOOST_CHECK_EQUAL(warnings.size(), 1u);
  BOOST_CHECK_EQUAL(d.settings().near_miss_range, 3);
  BOOST_CHECK_EQUAL(d.settings().encounter_range, 4);
  const Postings start = d.startupPostings();
  BOOST_CHECK_EQUAL(start[0].sval, "collision_range=3,near_miss_range=3,encounter_range=4");
}

BOOST_AUTO_TEST_CASE(jitter_after_the_closest_point_is_one_encounter) {
  CollisionDetector d;
  // Closing to 10 m, then opening with a 0.6 m wobble back in: one encounter, not two.
  const std::vector<double> ranges = {60, 40, 20, 10, 10.8, 10.3, 11.5, 20, 40, 60};
  double t = 0;
  for (double r : ranges) {
    d.handleNodeReport(report("abe", 0, 0, 0, 0, t), t);
    d.handleNodeReport(report("ben", r, 0, 0, 0, t), t);
    d.iterate(t, true);
    t += 1;
  }
  BOOST_CHECK_EQUAL(d.totals().encounters, 1u);
  BOOST_REQUIRE_EQUAL(d.encounters().size(), 1u);
  BOOST_CHECK_CLOSE(d.encounters()[0].cpa, 10, 1e-9);
  // A real second approach (closing well below the range it reopened to) counts again.
  for (double r : {30.0, 12.0, 30.0}) {
    d.handleNodeReport(report("abe", 0, 0, 0, 0, t), t);
    d.handleNodeReport(report("ben", r, 0, 0, 0, t), t);
    d.iterate(t, true);
    t += 1;
  }
  BOOST_CHECK_EQUAL(d.totals().encounters, 2u);
}

BOOST_AUTO_TEST_CASE(reports_with_only_lat_lon_are_placed_by_the_mission_origin) {
  // As a shoreside hears Berta's vehicles: LAT/LON, no X/Y.
  CMOOSGeodesy geo;
  BOOST_REQUIRE(geo.Initialise(43.8253, -70.3304));
  CollisionDetector d;
  d.setGeodesy(&geo);
  const auto at = [&](const std::string& name, double x, double y, double t) {
    double lat = 0, lon = 0;
    BOOST_REQUIRE(geo.UTM2LatLong(x, y, lat, lon));
    std::ostringstream r;
    r << std::setprecision(12) << "NAME=" << name << ",LAT=" << lat << ",LON=" << lon
      << ",SPD=2,HDG=0,TIME=" << t;
    BOOST_REQUIRE(d.handleNodeReport(r.str(), t));
  };
  for (double t = 0; t <= 100; t += 0.5) {
    at("abe", -100 + 2 * t, 0, t);
    at("ben", 100 - 2 * t, 12, t);
    d.iterate(t, true);
  }
  BOOST_REQUIRE_EQUAL(d.encounters().size(), 1u);
  BOOST_CHECK_CLOSE(d.encounters()[0].cpa, 12, 1);
  // Without an origin such a report cannot be placed.
  CollisionDetector no_origin;
  BOOST_CHECK(!no_origin.handleNodeReport("NAME=abe,LAT=43.8253,LON=-70.3304,SPD=2,HDG=0", 0));
}
