#include <boost/test/unit_test.hpp>

#include "NodeRecord.h"

BOOST_AUTO_TEST_CASE(guide_csp_and_json_examples_parse_alike) {
  auto csp = stringToNodeRecord(
      "NAME=abe,SPD=1.9,HDG=190.45,DEP=0,LAT=43.82472523,LON=-70.33059595,TYPE=kayak,"
      "COLOR=yellow,MODE=MODE@ACTIVE:LOITERING,ALLSTOP=clear,INDEX=113,YAW=-1.753119,"
      "TIME=17398343683.8,LENGTH=4");
  auto json = stringToNodeRecord(
      R"({"NAME": "abe", "SPD": 1.9, "HDG": 190.45, "DEP": 0, "LAT": 43.82472523, )"
      R"("LON": -70.33059595, "TYPE": "kayak", "COLOR": "yellow", )"
      R"("MODE": "MODE@ACTIVE:LOITERING", "ALLSTOP": "clear", )"
      R"("INDEX": 113, "YAW": -1.753119, "TIME": 17398343683.8, "LENGTH": 4})");
  BOOST_REQUIRE(csp);
  BOOST_REQUIRE(json);
  BOOST_TEST(csp->mode == "MODE@ACTIVE:LOITERING");
  BOOST_TEST(*csp->index == 113u);
  BOOST_TEST(csp->getSpec() == json->getSpec());
  // Serializing gives the guide's strings back, field for field and in its order.
  BOOST_TEST(csp->getSpec() ==
             "NAME=abe,SPD=1.9,HDG=190.45,DEP=0,LAT=43.82472523,LON=-70.33059595,TYPE=kayak,"
             "COLOR=yellow,MODE=MODE@ACTIVE:LOITERING,ALLSTOP=clear,INDEX=113,YAW=-1.753119,"
             "TIME=17398343683.8,LENGTH=4");
  BOOST_TEST(csp->getJSON() ==
             R"({"NAME": "abe", "SPD": 1.9, "HDG": 190.45, "DEP": 0, "LAT": 43.82472523, )"
             R"("LON": -70.33059595, "TYPE": "kayak", "COLOR": "yellow", )"
             R"("MODE": "MODE@ACTIVE:LOITERING", "ALLSTOP": "clear", )"
             R"("INDEX": 113, "YAW": -1.753119, "TIME": 17398343683.8, "LENGTH": 4})");
}

BOOST_AUTO_TEST_CASE(guide_first_example_and_extras) {
  auto r = stringToNodeRecord(
      "NAME=alpha,TYPE=UUV,TIME=1252348077.59,X=51.71,Y=-35.50,LAT=43.824981,LON=-70.329755,"
      "SPD=2.00,HDG=118.85,YAW=118.84754,DEP=4.63,LENGTH=3.8,MODE=MODE@ACTIVE:LOITERING,"
      "ID=439,FUEL_TYPE=diesel");
  BOOST_REQUIRE(r);
  BOOST_TEST(*r->x == 51.71);
  BOOST_TEST(*r->y == -35.5);
  BOOST_REQUIRE(r->extras.size() == 2u);
  BOOST_TEST(r->extras[1].second == "diesel");
  BOOST_TEST(r->getSpec().find("ID=439,FUEL_TYPE=diesel") != std::string::npos);
}

BOOST_AUTO_TEST_CASE(bad_reports) {
  for (const char* s : {"", "X=1,Y=2", "NAME=a,X=abc", "NAME=a,junk", "{\"NAME\" \"a\"}",
                        "{NAME: 1}", "{\"NAME\": \"a\", \"X\": \"far\"}"})
    BOOST_TEST(!stringToNodeRecord(s), s);
}
