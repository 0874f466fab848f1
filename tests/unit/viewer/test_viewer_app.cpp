// pMarineViewer's app class through InProcessComms: mail into the scene, the page's
// messages into posts, the HTTP side (page, snapshot) without a browser.
#include <boost/test/unit_test.hpp>

#include "InProcessComms.h"
#include "MarineViewer.h"
#include "PngCodec.h"

namespace {

const char* const kMission = R"(
ServerHost = localhost
ServerPort = 9000
Community  = alpha
MOOSTimeWarp = 1
LatOrigin  = 43.825300
LongOrigin = -70.330400

ProcessConfig = pMarineViewer
{
  AppTick    = 4
  CommsTick  = 4
  http_port  = 0
  tiff_file  = forrest19.tif
  set_pan_x  = -90
  zoom       = 0.65
  vehicle_shape_scale = 1.5
  hash_viewable = true
  scope  = RETURN
  scope  = MVIEWER_LCLICK
  left_context[return] = RETURN_POINT = points = $(XPOS),$(YPOS)
  left_context[return] = RETURN = true
  button_one = DEPLOY # DEPLOY=true
  button_one = MOOS_MANUAL_OVERRIDE=false # RETURN=false
  button_two = RETURN # RETURN=true
  action  = MENU_KEY=deploy # DEPLOY = true # RETURN = false
  action  = UPDATES_RETURN=speed=1.4
}
)";

struct App {
  InProcessComms comms{"pMarineViewer", "alpha"};
  MarineViewer app;
  App() {
    BOOST_REQUIRE(
        app.StartUp("pMarineViewer", MissionFile::fromString(kMission, "alpha.moos"), comms));
    comms.Connect();
    app.Step();
  }
  std::vector<CMOOSMsg> posted(const std::string& var) { return comms.PostedTo(var); }
};

std::string warnings(const MarineViewer& app) {
  std::string s;
  for (const std::string& w : app.GetAppCast().getConfigWarnings()) s += w + "\n";
  return s;
}

}  // namespace

BOOST_FIXTURE_TEST_CASE(the_block_configures_cleanly_and_connecting_posts_the_start_up_vars, App) {
  BOOST_TEST(app.GetAppCast().getConfigWarningCount() == 0u, warnings(app));
  BOOST_TEST(posted("HELM_MAP_CLEAR").size() == 1u);
  BOOST_TEST(posted("PMV_CONNECT").size() == 1u);
  BOOST_REQUIRE(!posted("REGION_INFO").empty());
  BOOST_TEST(posted("REGION_INFO")[0].GetString().find("lat_datum=43.8253") != std::string::npos);
  BOOST_TEST(!posted("APPCAST_REQ").empty());
  BOOST_TEST(app.httpPort() > 0);
}

BOOST_FIXTURE_TEST_CASE(node_reports_and_shapes_from_mail_land_in_the_scene, App) {
  comms.Deliver(
      "NODE_REPORT_LOCAL",
      "NAME=alpha,X=60,Y=-40,SPD=1.2,HDG=90,TYPE=KAYAK,MODE=MODE@ACTIVE:SURVEYING,LENGTH=4");
  comms.Deliver("VIEW_SEGLIST", "pts={60,-40:60,-160:150,-160},label=alpha_waypt_survey");
  comms.Deliver("VIEW_POINT", "x=1,label=broken");
  app.Step();
  BOOST_REQUIRE(app.scene().vehicle("alpha"));
  BOOST_TEST(app.scene().vehicle("alpha")->x == 60);
  BOOST_TEST(app.scene().shapes().size() == 1u);
  BOOST_REQUIRE(posted("MVIEWER_UNHANDLED_MAIL").size() == 1u);
  BOOST_TEST(posted("MVIEWER_UNHANDLED_MAIL")[0].GetString() == "VIEW_POINT=x=1,label=broken");
  // A new vehicle: REGION_INFO again, for alogview.
  BOOST_TEST(posted("REGION_INFO").size() == 2u);
}

BOOST_FIXTURE_TEST_CASE(the_deploy_button_posts_deploy_true, App) {
  app.handlePageMessage(0, {{"t", "button"}, {"i", "1"}});
  BOOST_REQUIRE(posted("DEPLOY").size() == 1u);
  BOOST_TEST(posted("DEPLOY")[0].GetString() == "true");
  BOOST_TEST(posted("MOOS_MANUAL_OVERRIDE")[0].GetString() == "false");
  BOOST_TEST(posted("RETURN")[0].GetString() == "false");
  app.handlePageMessage(0, {{"t", "action"}, {"i", "0"}});
  BOOST_TEST(posted("DEPLOY").size() == 2u);
  BOOST_TEST(posted("RETURN").size() == 2u);
}

BOOST_FIXTURE_TEST_CASE(a_left_click_posts_the_clicked_coordinates, App) {
  comms.Deliver("NODE_REPORT_LOCAL", "NAME=alpha,X=0,Y=0,HDG=0,TYPE=kayak");
  app.Step();
  app.handlePageMessage(
      0, {{"t", "click"}, {"side", "left"}, {"x", "12.34"}, {"y", "-56.78"}, {"key", "return"}});
  BOOST_REQUIRE(posted("RETURN_POINT").size() == 1u);
  BOOST_TEST(posted("RETURN_POINT")[0].GetString() == "points = 12.3,-56.8");
  BOOST_TEST(posted("RETURN")[0].GetString() == "true");
  BOOST_REQUIRE(posted("MVIEWER_LCLICK").size() == 1u);
  const std::string generic = posted("MVIEWER_LCLICK")[0].GetString();
  BOOST_TEST(generic.find("x=12.3,y=-56.8,lat=43.82") == 0u, generic);
  BOOST_TEST(generic.find(",vname=alpha,counter=1") != std::string::npos, generic);
}

BOOST_FIXTURE_TEST_CASE(run_time_toggles_change_the_settings, App) {
  app.handlePageMessage(0, {{"t", "set"}, {"name", "hash_viewable"}, {"value", "toggle"}});
  BOOST_TEST(!app.scene().settings().hash_viewable);
  app.handlePageMessage(0, {{"t", "set"}, {"name", "polygon_viewable_all"}, {"value", "false"}});
  BOOST_TEST(!app.scene().settings().geo[static_cast<int>(ShapeKind::Polygon)].viewable);
}

BOOST_FIXTURE_TEST_CASE(the_page_and_a_snapshot_are_served, App) {
  HttpRequest page{"GET", "/", "/", {}, ""};
  HttpResponse r = app.serveHttp(page);
  BOOST_TEST(r.status == 200);
  BOOST_TEST(r.body.find("viewer.js") != std::string::npos);
  BOOST_TEST(app.serveHttp({"GET", "/viewer.js", "/viewer.js", {}, ""}).body.find("window.pmv") !=
             std::string::npos);
  BOOST_TEST(app.serveHttp({"GET", "/nope", "/nope", {}, ""}).status == 404);

  comms.Deliver("NODE_REPORT_LOCAL", "NAME=alpha,X=0,Y=0,HDG=0,TYPE=kayak,LENGTH=10");
  app.Step();
  HttpResponse png =
      app.serveHttp({"GET",
                     "/snapshot.png?w=120&h=90",
                     "/snapshot.png",
                     {{"w", "120"}, {"h", "90"}, {"cx", "0"}, {"cy", "0"}, {"mpp", "0.5"}},
                     ""});
  BOOST_TEST(png.status == 200);
  BOOST_TEST(png.content_type == "image/png");
  auto img = decodePng(png.body);
  BOOST_REQUIRE(img);
  BOOST_TEST(img->width == 120);
  BOOST_TEST(img->height == 90);
  const uint8_t* centre = img->at(60, 45);  // the active vehicle, red
  BOOST_TEST(int(centre[0]) == 255);
  BOOST_TEST(int(centre[1]) == 0);
}

BOOST_FIXTURE_TEST_CASE(appcasts_fill_the_tree_the_page_reads, App) {
  // An appcast in the original's wire form (src/moos/appcast).
  AppCast cast;
  cast.setProcName("pHelmIvP");
  cast.setNodeName("alpha");
  cast.setMessages("Helm Mode: SURVEYING\n");
  comms.Deliver("APPCAST", cast.serialize());
  app.Step();
  app.handlePageMessage(0, {{"t", "select"}, {"node", "alpha"}, {"app", "pHelmIvP"}});
  BOOST_TEST(app.GetAppCast().getConfigWarningCount() == 0u);
  // The viewer asked the new node for its appcasts.
  BOOST_TEST(!posted("APPCAST_REQ").empty());
}

BOOST_FIXTURE_TEST_CASE(realmcasts_reach_the_page_state_and_a_headless_viewer_asks_for_none, App) {
  comms.Deliver("REALMCAST_CHANNELS", "node=alpha#channels=MOOSDB_alpha,pHelmIvP,");
  RealmCast cast{"alpha", "pHelmIvP", 1, {"pHelmIvP   alpha (1)", "DEPLOY  2.00  true"}};
  comms.Deliver("REALMCAST", cast.serialize());
  app.Step();
  app.handlePageMessage(0, {{"t", "set"}, {"name", "content_mode"}, {"value", "toggle"}});
  app.handlePageMessage(0, {{"t", "rselect"}, {"node", "alpha"}, {"channel", "pHelmIvP"}});
  app.Step();
  const HttpResponse state = app.serveHttp({"GET", "/state.json", "/state.json", {}, ""});
  BOOST_TEST(state.body.find("\"channel\":\"pHelmIvP\",\"lines\":[\"pHelmIvP   alpha (1)\","
                             "\"DEPLOY  2.00  true\"]") != std::string::npos,
             state.body);
  // No page is open: nothing is shown, so nothing is asked of pRealm.
  BOOST_TEST(posted("REALMCAST_REQ").empty());
  BOOST_TEST(posted("REALMCAST_REQ_ALPHA").empty());
}
