#include "MarineViewer.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <ostream>

#include "DrawList.h"
#include "MBUtils.h"
#include "MOOSTime.h"
#include "PageAssets.h"
#include "PngCodec.h"
#include "ScenePageJson.h"

namespace {

// A page with this many bytes still unwritten is sent nothing new until it drains.
constexpr size_t kMaxQueuedBytes = 4u << 20;
constexpr int kDefaultHttpPort = 9080;

const std::vector<std::string>& fontSizes() {
  static const std::vector<std::string> v = {"xlarge", "large", "medium", "small", "xsmall"};
  return v;
}

}  // namespace

MarineViewer::MarineViewer() {
  SetAppSynopsis(
      "pMarineViewer renders the vehicles (NODE_REPORT) and the VIEW_* shapes of a mission on a "
      "page served at http://127.0.0.1:<http_port>/ (a browser on this machine, or through an "
      "ssh tunnel), with the original's buttons, Action menu, mouse contexts, scope and appcast "
      "panes. GET /snapshot.png?w=W&h=H renders the current view with OSMesa. Nobody needs to "
      "open the page: headless it costs little.");
  declareParams();
  Interface()
      .subscribes("NODE_REPORT, NODE_REPORT_LOCAL",
                  "vehicle positions (NODE_REPORT_UNC with "
                  "node_report_unc=true)")
      .subscribes("VIEW_POINT, VIEW_POLYGON, VIEW_SEGLIST, VIEW_SEGLR, VIEW_CIRCLE",
                  "geometry to draw (guide ch. 71)")
      .subscribes("VIEW_VECTOR, VIEW_MARKER, VIEW_RANGE_PULSE, VIEW_COMMS_PULSE", "geometry")
      .subscribes("VIEW_GRID, VIEW_GRID_CONFIG, VIEW_GRID_DELTA", "convex grids")
      .subscribes("TRAIL_RESET", "a vehicle name: clears its trail")
      .subscribes("APPCAST", "the appcasts of every app, for the infocast panes")
      .subscribes("REALMCAST, WATCHCAST, REALMCAST_CHANNELS",
                  "pRealm's casts and channels, for the realmcast panes")
      .subscribes("<scope variables>", "the scope fields")
      .publishes("HELM_MAP_CLEAR, PMV_CONNECT", "0, once on connecting")
      .publishes("REGION_INFO", "datum, image, zoom and pan, at start-up and for new vehicles")
      .publishes("MVIEWER_LCLICK, MVIEWER_RCLICK", "x=,y=,lat=,lon=,vname=,counter= of a click")
      .publishes("APPCAST_REQ, APPCAST_REQ_<NODE>", "appcast requests, as uMAC posts them")
      .publishes("REALMCAST_REQ, REALMCAST_REQ_<NODE>, REALMCAST_REQ_ALL",
                 "realmcast requests, while the realmcast pane is shown")
      .publishes("MVIEWER_UNHANDLED_MAIL", "mail the viewer could not parse")
      .publishes("PLOGGER_CMD", "COPY_FILE_REQUEST of the image, with log_the_image=true")
      .publishes("<buttons, actions, contexts>", "what the configuration names");
}

MarineViewer::~MarineViewer() {
  if (server_) server_->stop();
}

void MarineViewer::declareParams() {
  ParamTable& t = Params();
  for (const SceneSettings::Spec& spec : SceneSettings::specs()) {
    const std::string name = spec.name;
    auto apply = [this, name](const std::string& v, std::string& why) {
      return scene_.settings().set(name, v, why);
    };
    t.add(name, spec.type, spec.default_text, spec.doc, apply,
          name == "tiff_file" || name == "tiff_file_b");
    // The guide writes some with a dot (46.9.1, 46.16.2).
    for (const char* dotted :
         {"vehicles.name_color", "vehicles.name_viewable", "drop_point_viewable.all"})
      if (normalSettingName(dotted) == name)
        t.add(dotted, spec.type, spec.default_text, "same as " + name, apply);
  }
  t.add("http_port", http_port_, "TCP port of the page (0: any free one); --http_port=N overrides");
  t.add("http_bind", http_bind_, "address to serve on; --http_bind=ADDR overrides");
  for (int i = 1; i <= 20; ++i) {
    auto apply = [this, i](const std::string& v, std::string& why) {
      return buttons_.add(i, v, why);
    };
    static const char* const words[] = {"one",     "two",       "three",    "four",     "five",
                                        "six",     "seven",     "eight",    "nine",     "ten",
                                        "eleven",  "twelve",    "thirteen", "fourteen", "fifteen",
                                        "sixteen", "seventeen", "eighteen", "nineteen", "twenty"};
    t.add(std::string("button_") + words[i - 1], "label # VAR=value # ...", "",
          "an on-screen button (45.2.3); lines add to it", apply, true)
        .keepQuotes();
    t.add("button_" + std::to_string(i), "label # VAR=value # ...", "",
          std::string("same as button_") + words[i - 1], apply, true)
        .keepQuotes();
  }
  t.add(
       "action", "[menu_key=K #] VAR=value # ...", "", "an Action menu entry (46.13)",
       [this](const std::string& v, std::string& why) { return actions_.add(v, false, why); }, true)
      .keepQuotes();
  t.add(
       "action+", "[menu_key=K #] VAR=value # ...", "", "an Action entry, then a menu divider",
       [this](const std::string& v, std::string& why) { return actions_.add(v, true, why); }, true)
      .keepQuotes();
  t.addKeyed("left_context", "[key] = VAR = value",
             "a left-click post, in the Mouse-Context group key (46.14)",
             [this](const std::string& key, const std::string& v, std::string& why) {
               return contexts_.add(ClickContexts::kLeft, key, v, why);
             })
      .keepQuotes();
  t.addKeyed("right_context", "[key] = VAR = value", "a right-click post (46.14)",
             [this](const std::string& key, const std::string& v, std::string& why) {
               return contexts_.add(ClickContexts::kRight, key, v, why);
             })
      .keepQuotes();
  for (auto [name, side] : {std::pair{"lclick_ix_start", ClickContexts::kLeft},
                            std::pair{"rclick_ix_start", ClickContexts::kRight}}) {
    t.add(name, "int", "0", "first value of the click's index macro",
          [this, side](const std::string& v, std::string&) {
            int n = 0;
            if (!setIntOnString(n, stripBlankEnds(v))) return false;
            contexts_.setIndexStart(side, n);
            return true;
          });
  }
  t.add(
      "scope", "VAR, VAR, ...", "", "variables offered in the scope fields (46.11)",
      [this](const std::string& v, std::string&) {
        for (const std::string& var : parseString(v, ','))
          if (!stripBlankEnds(var).empty()) scope_vars_.push_back(stripBlankEnds(var));
        return true;
      },
      true);
  t.add(
      "cmd", "label=,var=,sval=|dval=,receivers=", "", "a commander pop-up command (46.15)",
      [this](const std::string& v, std::string& why) { return commander_.add(v, why); }, true);
  t.add(
      "ignore_name", "names", "", "vehicles (communities) whose mail is ignored (46.12)",
      [this](const std::string& v, std::string&) { return scene_.addIgnoreNames(v), true; }, true);
  t.add(
      "match_name", "names", "", "when given, only these vehicles' mail is used (46.12)",
      [this](const std::string& v, std::string&) { return scene_.addMatchNames(v), true; }, true);
  t.add(
      "marker", "type=,x=,y=|lat=,lon=,...", "", "a marker drawn from start-up (46.8.4)",
      [this](const std::string& v, std::string&) {
        return scene_.shapes().post(ShapeKind::Marker, v, 0) != GeoShapes::Outcome::Bad;
      },
      true);
  t.add("oparea", "polygon", "", "the operation area outline",
        [this](const std::string& v, std::string&) {
          std::string spec = v;
          if (!strContains(tolower(spec), "label=")) spec += ",label=oparea";
          return scene_.shapes().post(ShapeKind::Polygon, spec, 0) != GeoShapes::Outcome::Bad;
        });
  t.add(
      "op_vertex", "x=,y=[,group=,lcolor=,lwidth=,looped=]", "",
      "an operation area vertex; vertices of a group are joined",
      [this](const std::string& v, std::string&) {
        double x = 0, y = 0;
        std::string group = tokStringParse(v, "group", ',', '=');
        if (!tokParse(v, "x", ',', '=', x) || !tokParse(v, "y", ',', '=', y)) return false;
        const std::string label = "oparea_" + (group.empty() ? std::string("main") : group);
        const GeoShapes::Entry* e = scene_.shapes().find(ShapeKind::SegList, label);
        XYSegList s = e ? std::get<XYSegList>(e->shape) : XYSegList();
        s.add_vertex(x, y);
        s.set_label(label);
        const std::string color = tokStringParse(v, "lcolor", ',', '=');
        if (!color.empty()) s.set_edge_color(color);
        scene_.shapes().add(s, 0);
        return true;
      },
      true);
  t.add("log_the_image", log_the_image_, "ask pLogger to copy the image and .info (45.3.2)");
  t.add("node_report_unc", node_report_unc_, "take node reports from NODE_REPORT_UNC (46.16.6)");
  // The infocast panes (46.10, 46.16.4); the older appcast_* names as the original keeps them.
  auto choice = [this](const std::string& name, std::string& target,
                       std::vector<std::string> choices, const std::string& doc) {
    std::string type;
    for (const auto& c : choices) type += (type.empty() ? "" : "|") + c;
    Params().add(name, type, target, doc, [&target, choices](const std::string& v, std::string&) {
      for (const auto& c : choices)
        if (MOOSStrCmp(stripBlankEnds(v), c)) return target = c, true;
      return false;
    });
  };
  choice("content_mode", content_mode_, {"appcast", "realmcast"}, "what the infocast panes show");
  choice("refresh_mode", refresh_mode_, {"paused", "events", "streaming"},
         "how appcasts are requested");
  choice("appcast_color_scheme", appcast_color_scheme_, {"default", "indigo", "beige", "white"},
         "appcast pane colors");
  choice("realmcast_color_scheme", realmcast_color_scheme_,
         {"default", "indigo", "beige", "hillside", "white"}, "realmcast pane colors");
  for (const char* n :
       {"infocast_font_size", "appcast_font_size", "nodes_font_size", "procs_font_size"}) {
    ui_settings_[n] =
        std::string(n) == "infocast_font_size" || std::string(n) == "appcast_font_size" ? "medium"
                                                                                        : "large";
    choice(n, ui_settings_[n], fontSizes(), "font size of an infocast pane");
  }
  for (const char* n : {"infocast_viewable", "appcast_viewable"})
    t.add(n, infocast_viewable_, "show the infocast panes");
  for (const char* n : {"infocast_width", "appcast_width"})
    t.add(n, infocast_width_, 20, 70, "infocast panes' width, percent of the window");
  for (const char* n : {"infocast_height", "appcast_height"})
    t.add(n, infocast_height_, 30, 90, "the report pane's height, percent of the window");
  for (const std::string& n : RealmPane::optionNames()) {
    const bool on_by_default = n.find("show") != std::string::npos;
    t.add(n, "bool", on_by_default ? "true" : "false", "realmcast pane switch (46.10.6)",
          [this, n](const std::string& v, std::string&) { return realm_.setOption(n, v); });
  }
  t.add("realmcast_channel", "string", "", "the channel or watch cluster shown first",
        [this](const std::string& v, std::string&) { return realm_.setFirstChannel(v), true; });
  t.add(
      "watch_cluster", "key=<k>, vars=A:B:...", "",
      "a watch cluster (46.10.7); lines with one key add to it",
      [this](const std::string& v, std::string& why) { return realm_.addCluster(v, why); }, true);
}

void MarineViewer::PrintHelp(std::ostream& out) const {
  AppCastingMOOSApp::PrintHelp(out);
  out << "\nOptions of pMarineViewer:\n"
      << "  --http_port=<N>\n      Serve the page on port N (default 9080; 0 = any free port).\n"
      << "  --http_bind=<ADDR>\n      Serve on ADDR (default 127.0.0.1; 0.0.0.0 for every "
         "interface).\n";
}

bool MarineViewer::OnStartUp() {
  AppCastingMOOSApp::OnStartUp();
  if (auto p = CommandLine().value("http_port")) {
    if (!setIntOnString(http_port_, *p))
      reportConfigWarning("--http_port=" + *p + " is not a port");
  }
  if (auto b = CommandLine().value("http_bind")) http_bind_ = *b;
  double lat = 0, lon = 0;
  if (m_MissionReader.GetValue("LatOrigin", lat) && m_MissionReader.GetValue("LongOrigin", lon)) {
    if (!scene_.setDatum(lat, lon)) reportConfigWarning("LatOrigin/LongOrigin do not make a datum");
  }
  scene_.setTimeWarp(GetMOOSTimeWarp());
  loadImages();

  auto makeServer = [&](int port) {
    WebServerOptions opt;
    opt.bind = http_bind_;
    opt.port = port;
    server_ = std::make_unique<WebServer>(opt);
    server_->onHttp([this](const HttpRequest& r) { return serveHttp(r); });
    inbox_.listen(*server_);
  };
  makeServer(http_port_);
  std::string why;
  bool serving = server_->start(&why);
  if (!serving && http_port_ == kDefaultHttpPort) {
    // A second viewer on the machine (or a mission test beside a running one) still gets a
    // page: the kernel picks a free port, printed below and in the appcast.
    reportRunWarning(why + "; serving on a free port instead");
    makeServer(0);
    serving = server_->start(&why);
  }
  if (!serving) {
    reportRunWarning(why);
    server_.reset();
  } else {
    // Scripts and tests read the actual port from here (http_port = 0 picks a free one).
    std::cout << "pMarineViewer: serving http://" << http_bind_ << ":" << server_->port() << "/"
              << std::endl;
  }
  registerVariables();
  return true;
}

void MarineViewer::loadImages() {
  const SceneSettings& s = scene_.settings();
  const std::string mission_dir =
      std::filesystem::path(m_MissionReader.GetFileName()).parent_path().string();
  for (const std::string& name : s.tiff_files) {
    std::vector<std::string> tried;
    auto path = findGeoImage(name, mission_dir, &tried);
    if (!path) {
      image_notes_.push_back(name + ": not found (looked in " + std::to_string(tried.size()) +
                             " folders); gray background");
      continue;
    }
    std::string why;
    auto img = loadGeoImage(*path, scene_.geodesy(), &why);
    if (!img) {
      image_notes_.push_back(*path + ": " + why);
      continue;
    }
    image_notes_.push_back("image: " + *path);
    if (!image_) {
      image_ = std::make_shared<GeoImage>(std::move(*img));
      image_png_ = encodePng(image_->image);
      renderer_.setBackground(image_);
    }
  }
}

void MarineViewer::registerVariables() {
  AppCastingMOOSApp::RegisterVariables();
  for (const std::string& v : Scene::variables()) {
    if (v == "NODE_REPORT" && node_report_unc_)
      Register("NODE_REPORT_UNC", 0);
    else
      Register(v, 0);
  }
  Register("APPCAST", 0);
  for (const char* v : {"REALMCAST", "WATCHCAST", "REALMCAST_CHANNELS"}) Register(v, 0);
  Register("PHI_HOST_INFO", 0);
  for (const std::string& v : scope_vars_) Register(v, 0);
  if (!scope_vars_.empty()) scope_var_ = scope_vars_.front();
}

bool MarineViewer::OnConnectToServer() {
  AppCastingMOOSApp::OnConnectToServer();
  registerVariables();
  Notify("HELM_MAP_CLEAR", 0.0);
  Notify("PMV_CONNECT", 0.0);
  requests_ = std::make_unique<ViewerRequests>(GetMOOSName(), GetCommunityName());
  {
    std::lock_guard<std::mutex> lock(mutex_);
    realm_.setHome(GetCommunityName(), GetAppStartTime());
  }
  for (const RequestPost& p : requests_->startUp()) Notify(p.var, p.value);
  postRegionInfo();
  if (log_the_image_ && image_) {
    Notify("PLOGGER_CMD", "COPY_FILE_REQUEST = " + image_->tif_path);
    Notify("PLOGGER_CMD", "COPY_FILE_REQUEST = " + image_->info_path);
  }
  return true;
}

void MarineViewer::postRegionInfo() {
  const SceneSettings& s = scene_.settings();
  std::string info = "lat_datum=" + doubleToStringX(scene_.geodesy().GetOriginLatitude(), 8) +
                     ", lon_datum=" + doubleToStringX(scene_.geodesy().GetOriginLongitude(), 8);
  if (image_) info += ", img_file=" + std::filesystem::path(image_->tif_path).filename().string();
  info += ", zoom=" + doubleToStringX(s.zoom, 2) + ", pan_x=" + doubleToStringX(s.pan_x, 2) +
          ", pan_y=" + doubleToStringX(s.pan_y, 2);
  Notify("REGION_INFO", info);
}

bool MarineViewer::OnNewMail(MOOSMSG_LIST& mail) {
  AppCastingMOOSApp::OnNewMail(mail);
  const double now = MOOSTime();
  std::vector<std::string> unhandled;
  bool new_vehicle = false;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    for (const CMOOSMsg& msg : mail) {
      const std::string& key = msg.GetKey();
      const std::string value =
          msg.IsDouble() ? doubleToStringX(msg.GetDouble(), 6) : msg.GetString();
      if (scope_values_.count(key) ||
          std::find(scope_vars_.begin(), scope_vars_.end(), key) != scope_vars_.end())
        scope_values_[key] = {msg.GetTime(), value};
      if (key == "APPCAST") {
        if (auto cast = AppCast::fromString(value)) {
          if (tree_.add(*cast) == AppCastTree::Added::NewNode && requests_)
            for (const RequestPost& p : requests_->newNode(cast->getNodeName()))
              unhandled.push_back("\x01" + p.var + "\x01" + p.value);
          if (sel_node_.empty()) sel_node_ = cast->getNodeName();
          appcast_changed_ = true;
        }
        continue;
      }
      if (realm_.mail(key, value)) continue;
      if (!msg.IsString()) continue;
      const Scene::Mail r = scene_.handleMail(key, value, msg.GetCommunity(), now);
      if (r == Scene::Mail::Bad) {
        ++unhandled_;
        unhandled.push_back(key + "=" + value);
      }
    }
    if (scene_.vehicles().size() > vehicles_seen_) new_vehicle = true;
    vehicles_seen_ = scene_.vehicles().size();
  }
  for (const std::string& u : unhandled) {
    if (u[0] == '\x01') {
      const size_t split = u.find('\x01', 1);
      Notify(u.substr(1, split - 1), u.substr(split + 1));
    } else {
      Notify("MVIEWER_UNHANDLED_MAIL", u);
    }
  }
  if (new_vehicle) postRegionInfo();
  return true;
}

std::vector<std::string> MarineViewer::vehicleNames() const {
  std::vector<std::string> n;
  for (const auto& [name, v] : scene_.vehicles()) n.push_back(name);
  return n;
}

void MarineViewer::post(const std::vector<Poke>& pokes, uint64_t client) {
  std::string list;
  for (const Poke& p : pokes) {
    if (p.numeric)
      Notify(p.var, p.number);
    else
      Notify(p.var, p.value);
    ++posts_made_;
    last_post_ = p.var + "=" + p.value;
    if (!list.empty()) list += ",";
    appendJsonString(list, last_post_);
  }
  if (server_ && client) server_->send(client, "{\"t\":\"posted\",\"pokes\":[" + list + "]}");
}

void MarineViewer::handlePageMessage(uint64_t client, const PageMessage& m) {
  const std::string t = pageText(m, "t");
  const double now = MOOSTime();
  if (t == "open") {
    // Nothing yet: a page is sent the scene once it has said hello and had the hello back.
  } else if (t == "close") {
    std::lock_guard<std::mutex> lock(mutex_);
    clients_.erase(client);
  } else if (t == "hello") {
    if (!server_) return;
    {
      std::lock_guard<std::mutex> lock(mutex_);
      clients_[client] = SceneStream::Client();  // its next scene message is a full one
      server_->send(client, helloJson());
    }
    server_->send(client, settingsJson());  // takes the lock itself
    server_->send(client, appcastJson());
    std::lock_guard<std::mutex> lock(mutex_);
    server_->send(client, realm_.json());
  } else if (t == "button") {
    if (auto i = pageNumber(m, "i")) post(buttons_.press(static_cast<int>(*i), MOOSTime()), client);
  } else if (t == "action") {
    if (auto i = pageNumber(m, "i")) post(actions_.choose(static_cast<size_t>(*i)), client);
  } else if (t == "commander") {
    std::vector<std::string> names;
    {
      std::lock_guard<std::mutex> lock(mutex_);
      names = vehicleNames();
    }
    post(commander_.press(pageText(m, "label"), pageText(m, "receiver"), names), client);
  } else if (t == "click") {
    auto x = pageNumber(m, "x"), y = pageNumber(m, "y");
    if (!x || !y) return;
    ClickInfo info;
    info.x = *x, info.y = *y;
    info.utc = MOOSTime();
    {
      std::lock_guard<std::mutex> lock(mutex_);
      double lat = 0, lon = 0;
      if (scene_.geodesy().IsInitialised() && scene_.geodesy().UTM2LatLong(*x, *y, lat, lon))
        info.lat = lat, info.lon = lon;
      info.active = scene_.activeVehicle();
      info.closest = scene_.closestVehicle(*x, *y);
      if (const Scene::Vehicle* v = scene_.vehicle(info.active)) {
        double h = std::atan2(*x - v->x, *y - v->y) * 180 / M_PI;
        info.heading = h < 0 ? h + 360 : h;
      }
    }
    const auto side = pageText(m, "side") == "right" ? ClickContexts::kRight : ClickContexts::kLeft;
    post(contexts_.click(side, pageText(m, "key"), info), client);
  } else if (t == "view") {
    auto view = pageViewOf(m);
    if (!view) return;
    std::lock_guard<std::mutex> lock(mutex_);
    page_view_ = view;
  } else if (t == "set") {
    const std::string name = pageText(m, "name"), value = pageText(m, "value");
    if (name == "refresh_mode") {
      if (refreshModeFromString(value)) refresh_mode_ = tolower(value);
    } else if (name == "content_mode") {
      // "a" switches between the two, as in the original.
      if (value == "toggle")
        content_mode_ = content_mode_ == "appcast" ? "realmcast" : "appcast";
      else if (value == "appcast" || value == "realmcast")
        content_mode_ = value;
      appcast_changed_ = true;
      std::lock_guard<std::mutex> lock(mutex_);
      realm_.changed = true;
    } else if (name == "infocast_viewable") {
      bool b = !infocast_viewable_;
      if (value == "toggle" || setBooleanOnString(b, value)) infocast_viewable_ = b;
    } else if (name == "realmcast_color_scheme" || name == "appcast_color_scheme") {
      static const std::vector<std::string> schemes = {"indigo", "beige", "hillside", "white",
                                                       "default"};
      std::string& scheme =
          name == "appcast_color_scheme" ? appcast_color_scheme_ : realmcast_color_scheme_;
      auto it = std::find(schemes.begin(), schemes.end(), scheme);
      if (value == "cycle")
        scheme = it == schemes.end() || it + 1 == schemes.end() ? schemes[0] : *(it + 1);
      else if (std::find(schemes.begin(), schemes.end(), value) != schemes.end())
        scheme = value;
    } else if (std::find(RealmPane::optionNames().begin(), RealmPane::optionNames().end(), name) !=
               RealmPane::optionNames().end()) {
      std::lock_guard<std::mutex> lock(mutex_);
      realm_.setOption(name, value);
    } else {
      std::lock_guard<std::mutex> lock(mutex_);
      std::string why;
      if (!scene_.settings().set(name, value, why)) return;
      scene_.settingsChanged();
    }
    if (server_) server_->broadcast(settingsJson());
  } else if (t == "cmd") {
    const std::string c = pageText(m, "c");
    std::lock_guard<std::mutex> lock(mutex_);
    if (c == "cycle_active")
      scene_.cycleActiveVehicle();
    else if (c == "remove_stale")
      scene_.removeStale(now);
    else if (c == "clear_trails")
      scene_.resetTrails();
  } else if (t == "select") {
    sel_node_ = pageText(m, "node");
    sel_app_ = pageText(m, "app");
    appcast_changed_ = true;
  } else if (t == "rselect") {
    std::lock_guard<std::mutex> lock(mutex_);
    realm_.select(pageText(m, "node"), pageText(m, "channel"));
  } else if (t == "scope") {
    scope_var_ = pageText(m, "var");
    if (std::find(scope_vars_.begin(), scope_vars_.end(), scope_var_) == scope_vars_.end() &&
        !scope_var_.empty()) {
      scope_vars_.push_back(scope_var_);
      Register(scope_var_, 0);
    }
  }
}

bool MarineViewer::Iterate() {
  AppCastingMOOSApp::Iterate();
  {
    std::lock_guard<std::mutex> lock(mutex_);
    scene_.update(MOOSTime());
  }
  for (const auto& [client, m] : inbox_.take()) handlePageMessage(client, m);
  if (requests_ && IsConnected()) {
    const RefreshMode mode = refreshModeFromString(refresh_mode_).value_or(RefreshMode::Events);
    for (const RequestPost& p : requests_->periodic(mode, sel_node_, sel_app_, MOOSRealTime()))
      Notify(p.var, p.value);
    std::vector<RequestPost> realm;
    {
      std::lock_guard<std::mutex> lock(mutex_);
      realm = realm_.requests(realmShown(), MOOSRealTime());
    }
    for (const RequestPost& p : realm) Notify(p.var, p.value);
  }
  sendToClients();
  AppCastingMOOSApp::PostReport();
  return true;
}

void MarineViewer::sendToClients() {
  if (!server_ || server_->clientCount() == 0) return;
  const double now = MOOSTime();
  const double real = MOOSRealTime();
  std::lock_guard<std::mutex> lock(mutex_);
  for (auto& [id, client] : clients_) {
    if (server_->queuedBytes(id) > kMaxQueuedBytes) continue;
    std::string msg = SceneStream::update(scene_, now, client);
    if (!msg.empty()) server_->send(id, std::move(msg));
  }
  // Only to pages that have had their hello: a page opened a moment ago would otherwise
  // take a status for its first message, before it knows the buttons or the title.
  const auto toGreeted = [&](const std::string& text) {
    for (const auto& entry : clients_) server_->send(entry.first, text);
  };
  if (real - last_status_sent_ >= 0.25) {
    last_status_sent_ = real;
    toGreeted(statusJson(now));
  }
  if (content_mode_ == "realmcast" && realm_.changed && real - last_realm_sent_ >= 0.3) {
    realm_.changed = false;
    last_realm_sent_ = real;
    toGreeted(realm_.json());
  }
  if (appcast_changed_ && real - last_appcast_sent_ >= 0.3) {
    appcast_changed_ = false;
    last_appcast_sent_ = real;
    toGreeted(appcastJson());
  }
}

bool MarineViewer::realmShown() const {
  return content_mode_ == "realmcast" && infocast_viewable_ && refresh_mode_ != "paused" &&
         server_ && server_->clientCount() > 0;
}

std::string MarineViewer::helloJson() const {
  std::string j = "{\"t\":\"hello\",\"title\":" +
                  jsonString("pMarineViewer " + GetMOOSName() + " (" + m_host_community + ")");
  j += ",\"outlines\":" + vehicleOutlinesJson();
  j += ",\"buttons\":[";
  bool first = true;
  for (const auto& [i, b] : buttons_.buttons()) {
    std::string tip;
    for (const std::string& p : b.pairs) tip += (tip.empty() ? "" : " # ") + p;
    j += std::string(first ? "" : ",") + "{\"i\":" + std::to_string(i) +
         ",\"label\":" + jsonString(b.label.empty() ? "button_" + std::to_string(i) : b.label) +
         ",\"tip\":" + jsonString(tip) + "}";
    first = false;
  }
  j += "],\"actions\":[";
  first = true;
  for (const ViewerActions::Item& a : actions_.items()) {
    j += std::string(first ? "" : ",") +
         "{\"label\":" + jsonString(a.poke.var + "=" + a.poke.value) +
         ",\"key\":" + jsonString(a.key) + ",\"sep\":" + (a.separator_after ? "true" : "false") +
         "}";
    first = false;
  }
  auto list = [](const std::vector<std::string>& v) {
    std::string s = "[";
    for (size_t i = 0; i < v.size(); ++i) s += (i ? "," : "") + jsonString(v[i]);
    return s + "]";
  };
  j += "],\"left\":" + list(contexts_.keys(ClickContexts::kLeft));
  j += ",\"right\":" + list(contexts_.keys(ClickContexts::kRight));
  j += ",\"scope\":" + list(scope_vars_);
  j += ",\"commander\":{";
  std::vector<std::string> receivers = {"shore", "all"};
  for (const std::string& n : vehicleNames()) receivers.push_back(n);
  first = true;
  for (const std::string& r : receivers) {
    auto labels = commander_.labels(r, vehicleNames());
    if (labels.empty()) continue;
    j += std::string(first ? "" : ",") + jsonString(r) + ":" + list(labels);
    first = false;
  }
  j += "},\"infocast\":{\"viewable\":" + std::string(infocast_viewable_ ? "true" : "false") +
       ",\"width\":" + jsonNumber(infocast_width_) + ",\"height\":" + jsonNumber(infocast_height_) +
       ",\"content\":" + jsonString(content_mode_) +
       ",\"scheme\":" + jsonString(appcast_color_scheme_) +
       ",\"realm_scheme\":" + jsonString(realmcast_color_scheme_) + "}";
  j += ",\"full_screen\":" + std::string(scene_.settings().full_screen ? "true" : "false");
  const SceneSettings& s = scene_.settings();
  if (s.view_center)
    j += ",\"view\":{\"cx\":" + jsonNumber(s.view_center->first) +
         ",\"cy\":" + jsonNumber(s.view_center->second) + ",\"mpp\":" + jsonNumber(0.5 / s.zoom) +
         "}";
  else if (image_)
    j += ",\"view\":{\"cx\":" + jsonNumber((image_->x_west + image_->x_east) / 2 + s.pan_x) +
         ",\"cy\":" + jsonNumber((image_->y_south + image_->y_north) / 2 + s.pan_y) +
         ",\"mpp\":" + jsonNumber((image_->x_east - image_->x_west) / 1000 / s.zoom) + "}";
  if (image_)
    j += ",\"background\":{\"url\":\"/background.png\",\"x_west\":" + jsonNumber(image_->x_west) +
         ",\"x_east\":" + jsonNumber(image_->x_east) +
         ",\"y_south\":" + jsonNumber(image_->y_south) +
         ",\"y_north\":" + jsonNumber(image_->y_north) + "}";
  return j + "}";
}

std::string MarineViewer::settingsJson() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return "{\"t\":\"settings\",\"values\":" +
         pageSettingsJson(scene_.settings(),
                          {{"refresh_mode", refresh_mode_},
                           {"content_mode", content_mode_},
                           {"appcast_color_scheme", appcast_color_scheme_},
                           {"realmcast_color_scheme", realmcast_color_scheme_}}) +
         "}";
}

std::string MarineViewer::statusJson(double now) const {
  std::string j = "{\"t\":\"status\",\"time\":" + jsonNumber(now - GetAppStartTime()) +
                  ",\"warp\":" + jsonNumber(GetMOOSTimeWarp()) +
                  ",\"active\":" + activeVehicleJson(scene_, now);
  j += ",\"scope\":{\"var\":" + jsonString(scope_var_);
  if (auto it = scope_values_.find(scope_var_); it != scope_values_.end())
    j += ",\"time\":" + jsonNumber(it->second.first - GetAppStartTime()) +
         ",\"value\":" + jsonString(it->second.second);
  return j + "}}";
}

std::string MarineViewer::appcastJson() const {
  auto counts = [](const std::string& name, unsigned ac, unsigned cw, unsigned rw) {
    return "{\"name\":" + jsonString(name) + ",\"ac\":" + std::to_string(ac) +
           ",\"cw\":" + std::to_string(cw) + ",\"rw\":" + std::to_string(rw) + "}";
  };
  std::string j = "{\"t\":\"appcast\",\"nodes\":[";
  for (size_t i = 0; i < tree_.nodes().size(); ++i) {
    const AppCastTree::Node& n = tree_.nodes()[i];
    j += (i ? "," : "") + counts(n.name, n.received(), n.configWarnings(), n.runWarnings());
  }
  j += "],\"apps\":[";
  std::string report;
  if (const AppCastTree::Node* n = tree_.node(sel_node_)) {
    for (size_t i = 0; i < n->apps.size(); ++i) {
      const AppCastTree::App& a = n->apps[i];
      j += (i ? "," : "") + counts(a.name, a.received, a.configWarnings(), a.runWarnings());
    }
    if (const AppCastTree::App* a = tree_.app(sel_node_, sel_app_))
      report = a->latest.getFormattedString();
  }
  return j + "],\"node\":" + jsonString(sel_node_) + ",\"app\":" + jsonString(sel_app_) +
         ",\"report\":" + jsonString(report) + "}";
}

HttpResponse MarineViewer::serveHttp(const HttpRequest& req) {
  if (req.method != "GET") return {405, "text/plain; charset=utf-8", "GET only", {}};
  if (const PageAsset* a = findPageAsset(req.path))
    return {200, std::string(a->content_type), std::string(a->body), {}};
  if (req.path == "/snapshot.png") {
    Image img;
    {
      std::lock_guard<std::mutex> lock(mutex_);
      const SnapshotAsk ask = snapshotAsk(req, page_view_);
      const SceneView v = ask.view ? *ask.view : fitView(sceneBounds(scene_), ask.w, ask.h);
      img = renderer_.render(scene_, v, ask.w, ask.h, MOOSTime());
    }
    if (img.empty()) return {503, "text/plain; charset=utf-8", "OSMesa could not render", {}};
    return {200, "image/png", encodePng(img), {}};
  }
  if (req.path == "/background.png" && image_) return {200, "image/png", image_png_, {}};
  if (req.path == "/state.json") {
    std::lock_guard<std::mutex> lock(mutex_);
    std::string j = "{\"vehicles\":" + vehiclePositionsJson(scene_);
    j += ",\"shapes\":" + std::to_string(scene_.shapes().size()) +
         ",\"pages\":" + std::to_string(server_ ? server_->clientCount() : 0) +
         ",\"posts\":" + std::to_string(posts_made_) + ",\"realmcast\":" + realm_.json() + "}";
    return {200, "application/json", j, {}};
  }
  return {404, "text/plain; charset=utf-8", "not found: " + req.path, {}};
}

bool MarineViewer::buildReport() {
  std::lock_guard<std::mutex> lock(mutex_);
  if (server_)
    m_msgs << "Serving: http://" << http_bind_ << ":" << server_->port() << "/  ("
           << server_->clientCount() << " page(s) open)\n";
  else
    m_msgs << "Not serving a page (see the run warnings)\n";
  for (const std::string& n : image_notes_) m_msgs << "Background " << n << "\n";
  if (image_notes_.empty()) m_msgs << "Background: gray (no tiff_file)\n";
  m_msgs << "Vehicles: " << scene_.vehicles().size() << "   Shapes: " << scene_.shapes().size()
         << "   Active: " << (scene_.activeVehicle().empty() ? "none" : scene_.activeVehicle())
         << "\n";
  m_msgs << "Posts from the page: " << posts_made_
         << (last_post_.empty() ? "" : "  (last: " + last_post_ + ")") << "\n";
  m_msgs << "Unhandled mail: " << unhandled_ << "\n";
  m_msgs << "Appcast nodes: " << tree_.nodes().size() << "   appcasts: " << tree_.received()
         << "\n";
  return true;
}

void MarineViewer::OnQuit() {
  if (server_) server_->stop();
}
