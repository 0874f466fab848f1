#include "UMACView.h"

#include <iostream>

#include "DrawList.h"
#include "MBUtils.h"
#include "MOOSTime.h"
#include "PageAssets.h"
#include "ViewerPage.h"

namespace {

// The viewer page with the map and the fields taken away: the panes are the page.
std::string macViewPage() {
  return viewerPage("uMACView",
                    "<style>#mapwrap, #bottom, #menu-action-wrap, #menu-context-wrap, .menu { "
                    "display: none; }"
                    " #infocast { width: 100% !important; display: flex !important; }"
                    " #nodes, #apps { height: 18%; }</style>\n",
                    "");
}

}  // namespace

UMACView::UMACView() {
  SetAppSynopsis(
      "The appcast viewer as a page: the nodes and apps heard from with their appcast and "
      "warning counts, and any app's appcast, on http://127.0.0.1:<http_port>/, asked for on "
      "demand (APPCAST_REQ) as the refresh mode says.");
  SetMissionFileRequired(false);
  SetConfigBlockOptional();
  ParamTable& t = Params();
  t.add("http_port", http_port_, "TCP port of the page (0: any free one); --http_port=N overrides");
  t.add("http_bind", http_bind_, "address to serve on; --http_bind=ADDR overrides");
  auto choice = [this, &t](const std::string& name, std::string& target,
                           std::vector<std::string> choices, const std::string& doc) {
    std::string type;
    for (const auto& c : choices) type += (type.empty() ? "" : "|") + c;
    t.add(name, type, target, doc, [&target, choices](const std::string& v, std::string&) {
      for (const auto& c : choices)
        if (MOOSStrCmp(stripBlankEnds(v), c)) return target = c, true;
      return false;
    });
  };
  choice("refresh_mode", refresh_mode_, {"paused", "events", "streaming"},
         "how appcasts are requested");
  choice("content_mode", content_mode_, {"appcast", "realmcast"}, "what the panes show");
  choice("appcast_color_scheme", appcast_color_scheme_, {"default", "indigo", "beige", "white"},
         "appcast pane colors");
  choice("realmcast_color_scheme", realmcast_color_scheme_,
         {"default", "indigo", "beige", "hillside", "white"}, "realmcast pane colors");
  for (const char* n : {"infocast_font_size", "nodes_font_size", "procs_font_size"}) {
    ui_[n] = std::string(n) == "infocast_font_size" ? "medium" : "large";
    choice(n, ui_[n], {"xlarge", "large", "medium", "small", "xsmall"}, "a pane's font size");
  }
  t.add("infocast_height", infocast_height_, 30, 90, "the report pane's height, percent");
  for (const char* n :
       {"realmcast_show_source", "realmcast_show_community", "realmcast_show_subscriptions",
        "realmcast_show_masked", "realmcast_wrap_content", "realmcast_trunc_content",
        "realmcast_time_format_utc"}) {
    ui_[n] = std::string(n).find("show") != std::string::npos ? "true" : "false";
    t.add(n, "bool", ui_[n], "realmcast pane option (accepted; realmcasts are not shown)",
          [this, n](const std::string& v, std::string&) {
            bool b = false;
            if (!setBooleanOnString(b, stripBlankEnds(v))) return false;
            ui_[n] = b ? "true" : "false";
            return true;
          });
  }
  Interface()
      .subscribes("APPCAST", "the appcasts of every app on every node heard from")
      .subscribes("REALMCAST, WATCHCAST", "accepted, not shown (docs/umacview.md)")
      .publishes("APPCAST_REQ, APPCAST_REQ_<NODE>", "appcast requests, as uMAC posts them")
      .publishes("APPCAST", "its own appcast, when asked");
}

UMACView::~UMACView() {
  if (server_) server_->stop();
}

void UMACView::PrintHelp(std::ostream& out) const {
  AppCastingMOOSApp::PrintHelp(out);
  out << "\nOptions of uMACView:\n"
      << "  --http_port=<N>\n      Serve the page on port N (default 9091; 0 = any free port).\n"
      << "  --http_bind=<ADDR>\n      Serve on ADDR (default 127.0.0.1).\n";
}

bool UMACView::OnStartUp() {
  AppCastingMOOSApp::OnStartUp();
  if (auto p = CommandLine().value("http_port"))
    if (!setIntOnString(http_port_, *p))
      reportConfigWarning("--http_port=" + *p + " is not a port");
  if (auto b = CommandLine().value("http_bind")) http_bind_ = *b;
  if (content_mode_ == "realmcast")
    reportConfigWarning("content_mode = realmcast: realmcasts are not shown yet; appcasts are");
  WebServerOptions o;
  o.bind = http_bind_;
  o.port = http_port_;
  server_ = std::make_unique<WebServer>(o);
  server_->onHttp([](const HttpRequest& r) -> HttpResponse {
    if (r.path == "/" || r.path == "/index.html")
      return {200, "text/html; charset=utf-8", macViewPage(), {}};
    if (const PageAsset* a = findPageAsset(r.path))
      return {200, std::string(a->content_type), std::string(a->body), {}};
    return {404, "text/plain; charset=utf-8", "not found: " + r.path, {}};
  });
  inbox_.listen(*server_);
  std::string why;
  if (!server_->start(&why)) {
    reportRunWarning(why);
    server_.reset();
  } else {
    std::cout << "uMACView: serving http://" << http_bind_ << ":" << server_->port() << "/"
              << std::endl;
  }
  return true;
}

bool UMACView::OnConnectToServer() {
  AppCastingMOOSApp::OnConnectToServer();
  Register("APPCAST", 0);
  requests_ = std::make_unique<ViewerRequests>(GetMOOSName(), GetCommunityName());
  for (const RequestPost& p : requests_->startUp()) Notify(p.var, p.value);
  return true;
}

bool UMACView::OnNewMail(MOOSMSG_LIST& mail) {
  AppCastingMOOSApp::OnNewMail(mail);
  for (const CMOOSMsg& msg : mail) {
    if (msg.GetKey() != "APPCAST" || !msg.IsString()) continue;
    auto cast = AppCast::fromString(msg.GetString());
    if (!cast) continue;
    const bool new_node = !panes_.tree().node(cast->getNodeName());
    if (panes_.add(*cast)) changed_ = true;
    if (new_node && requests_)
      for (const RequestPost& p : requests_->newNode(cast->getNodeName())) Notify(p.var, p.value);
  }
  return true;
}

std::string UMACView::helloJson() const {
  // What viewer.js's hello handler reads; the map parts are empty.
  std::string j = "{\"t\":\"hello\",\"title\":";
  appendJsonString(j, "uMACView " + GetMOOSName() + " (" + GetCommunityName() + ")");
  j += ",\"outlines\":{},\"buttons\":[],\"actions\":[],\"left\":[],\"right\":[],\"scope\":[],"
       "\"commander\":{},\"infocast\":{\"viewable\":true,\"width\":100,\"height\":";
  j += std::to_string(static_cast<int>(infocast_height_)) + ",\"content\":";
  appendJsonString(j, content_mode_);
  j += ",\"scheme\":";
  appendJsonString(j, appcast_color_scheme_);
  return j + "},\"full_screen\":false}";
}

std::string UMACView::settingsJson() const {
  std::string j = "{\"t\":\"settings\",\"values\":{\"refresh_mode\":";
  appendJsonString(j, refresh_mode_);
  return j + "}}";
}

void UMACView::handlePageMessage(uint64_t client, const PageMessage& m) {
  const std::string t = pageText(m, "t");
  if (t == "hello" && server_) {
    server_->send(client, helloJson());
    server_->send(client, settingsJson());
    server_->send(client, panes_.json());
  } else if (t == "select") {
    panes_.select(pageText(m, "node"), pageText(m, "app"));
    changed_ = true;
  } else if (t == "set" && pageText(m, "name") == "refresh_mode") {
    if (refreshModeFromString(pageText(m, "value"))) refresh_mode_ = tolower(pageText(m, "value"));
    if (server_) server_->broadcast(settingsJson());
  }
}

bool UMACView::Iterate() {
  AppCastingMOOSApp::Iterate();
  for (const auto& [client, m] : inbox_.take()) handlePageMessage(client, m);
  if (requests_ && IsConnected()) {
    const RefreshMode mode = refreshModeFromString(refresh_mode_).value_or(RefreshMode::Events);
    for (const RequestPost& p :
         requests_->periodic(mode, panes_.node(), panes_.app(), MOOSRealTime()))
      Notify(p.var, p.value);
  }
  if (server_ && changed_ && MOOSRealTime() - last_sent_ >= 0.3) {
    changed_ = false;
    last_sent_ = MOOSRealTime();
    server_->broadcast(panes_.json());
  }
  AppCastingMOOSApp::PostReport();
  return true;
}

bool UMACView::buildReport() {
  if (server_)
    m_msgs << "Serving: http://" << http_bind_ << ":" << server_->port() << "/  ("
           << server_->clientCount() << " page(s) open)\n";
  m_msgs << "Refresh mode: " << refresh_mode_ << "\nNodes: " << panes_.tree().nodes().size()
         << "   Appcasts: " << panes_.tree().received() << "\n";
  return true;
}

void UMACView::OnQuit() {
  if (server_) server_->stop();
}
