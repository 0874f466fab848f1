#include "AlogView.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "DrawList.h"
#include "MBUtils.h"
#include "PageAssets.h"
#include "PngCodec.h"
#include "RegionInfo.h"
#include "ScenePageJson.h"
#include "ViewerPage.h"

namespace {

constexpr size_t kMaxQueuedBytes = 4u << 20;
constexpr size_t kHistoryRows = 25;    // VarPlot rows before and after the present
constexpr size_t kPaneEvents = 40;     // warnings, errors, life events, mode changes shown
constexpr size_t kPlotBuckets = 600;   // LogPlot points
constexpr double kPaneInterval = 0.2;  // real seconds between pane updates while playing

// NaN (no value) as null, where jsonNumber writes 0.
std::string jn(double v) { return std::isnan(v) ? "null" : jsonNumber(v); }

// Numbers that need more digits than appendJsonNumber's (times, UTC).
std::string jt(double v) { return std::isfinite(v) ? doubleToStringX(v, 3) : "null"; }

std::string events(const std::vector<HelmTimeline::Event>& list, double shift) {
  std::string out = "[";
  for (size_t i = 0; i < list.size(); ++i)
    out += (i ? ",[" : "[") + jt(list[i].t + shift) + "," + jsonString(list[i].text) + "]";
  return out + "]";
}

std::string sampleJson(const IpfSample& s) {
  std::string j = "{\"name\":" + jsonString(s.behavior) + ",\"pwt\":" + jn(s.pwt) +
                  ",\"pcs\":" + std::to_string(s.pieces) + ",\"xv\":" + jsonString(s.x_var) +
                  ",\"yv\":" + jsonString(s.y_var) + ",\"min\":" + jn(s.min) +
                  ",\"max\":" + jn(s.max);
  auto list = [](const std::vector<double>& v) {
    std::string out = "[";
    for (size_t i = 0; i < v.size(); ++i) out += (i ? "," : "") + jn(v[i]);
    return out + "]";
  };
  return j + ",\"xs\":" + list(s.xs) + ",\"ys\":" + list(s.ys) + ",\"v\":" + list(s.values) + "}";
}

// The page is viewer.js's, with alogview's script and style added.
std::string replayPage() {
  return viewerPage("alogview", "",
                    "<link rel=\"stylesheet\" href=\"alogview.css\">\n"
                    "<script src=\"alogview.js\"></script>\n");
}

}  // namespace

AlogView::AlogView(AlogViewOptions options) : opt_(std::move(options)) {}

AlogView::~AlogView() { stop(); }

bool AlogView::open(std::string& why, std::ostream& log) {
  if (!logs_.open(opt_.files, why)) return false;
  SceneReplay::Setup setup;
  std::vector<std::string> warnings = opt_.warnings;
  applySceneOptions(opt_, setup.settings, warnings);
  if (opt_.quick)
    for (int k = 0; k <= static_cast<int>(ShapeKind::Grid); ++k)
      setup.settings.geo[k].viewable = false;
  for (const std::string& w : warnings) log << "alogview: " << w << "\n";

  // The region the viewer was looking at during the mission: datum, image, pan and zoom.
  std::vector<std::string> images = opt_.backgrounds;
  for (size_t i = 0; i < logs_.size(); ++i) {
    const auto& entries = logs_.log(i).entries("REGION_INFO");
    if (entries.empty()) continue;
    std::string storage;
    AlogEntry e;
    if (!logs_.log(i).entryAt(entries.front().off, storage, e)) continue;
    const RegionInfo r = parseRegionInfo(std::string(trimmedValue(e)));
    if (r.lat_datum && r.lon_datum && !setup.datum) setup.datum = {{*r.lat_datum, *r.lon_datum}};
    if (!r.img_file.empty()) images.push_back(r.img_file);
    region_zoom_ = r.zoom, region_pan_x_ = r.pan_x, region_pan_y_ = r.pan_y;
    break;
  }
  const std::string dir = std::filesystem::path(opt_.files.front()).parent_path().string();
  for (const std::string& name : images) {
    std::vector<std::string> tried;
    auto path = findGeoImage(name, dir, &tried);
    if (!path) {
      log << "alogview: background " << name << " not found; looked in:\n";
      for (const std::string& t : tried) log << "    Dir: [" << t << "]\n";
      continue;
    }
    CMOOSGeodesy datum;
    if (!setup.datum) {
      // Without REGION_INFO the .info file's datum places the image.
      std::ifstream in(std::filesystem::path(*path).replace_extension(".info"));
      std::stringstream text;
      text << in.rdbuf();
      if (auto info = parseGeoImageInfo(text.str()); info && info->datum_lat && info->datum_lon)
        setup.datum = {{*info->datum_lat, *info->datum_lon}};
    }
    if (setup.datum) datum.Initialise(setup.datum->first, setup.datum->second);
    std::string img_why;
    auto img = loadGeoImage(*path, datum, &img_why);
    if (!img) {
      log << "alogview: " << *path << ": " << img_why << "\n";
      continue;
    }
    log << "alogview: background image " << *path << "\n";
    if (!image_) {
      image_ = std::make_shared<GeoImage>(std::move(*img));
      image_png_ = encodePng(image_->image);
      renderer_.setBackground(image_);
    }
  }
  replay_ = std::make_unique<SceneReplay>(logs_, std::move(setup));
  for (size_t i = 0; i < logs_.size(); ++i) {
    helms_.push_back(std::make_unique<HelmTimeline>(logs_.log(i)));
    ipfs_.push_back(std::make_unique<IpfTimeline>(logs_.log(i)));
  }
  time_ = opt_.now_time ? std::clamp(*opt_.now_time, startTime(), endTime()) : startTime();
  return true;
}

double AlogView::startTime() const {
  const double t = logs_.startTime();
  return opt_.min_time ? std::max(t, *opt_.min_time) : t;
}

double AlogView::endTime() const {
  const double t = logs_.endTime();
  return std::max(startTime(), opt_.max_time ? std::min(t, *opt_.max_time) : t);
}

void AlogView::setTime(double t) { time_ = std::clamp(t, startTime(), endTime()); }

void AlogView::seek(double t) {
  setTime(t);
  if (time_ > logs_.indexedTime()) logs_.indexUntil(time_);
  replay_->seek(time_);
}

SceneView AlogView::viewFor(const Scene& scene, int width, int height) const {
  const double zoom = opt_.zoom > 0 ? opt_.zoom : 1;
  if (image_) {
    SceneView v;
    v.cx = (image_->x_west + image_->x_east) / 2 + opt_.pan_x;
    v.cy = (image_->y_south + image_->y_north) / 2 + opt_.pan_y;
    v.mpp = std::max((image_->x_east - image_->x_west) / width,
                     (image_->y_north - image_->y_south) / height) /
            zoom;
    return v;
  }
  SceneView v = fitView(sceneBounds(scene), width, height);
  v.cx += opt_.pan_x;
  v.cy += opt_.pan_y;
  v.mpp /= zoom;
  return v;
}

Image AlogView::frame(double t, int width, int height, std::optional<SceneView> view) {
  seek(t);
  const Scene& scene = replay_->scene();
  return renderer_.render(scene, view ? *view : viewFor(scene, width, height), width, height,
                          time_);
}

bool AlogView::renderPng(const std::string& path, double t, std::string& why) {
  Image img = frame(t, opt_.width, opt_.height);
  if (img.empty()) {
    why = "OSMesa could not render";
    return false;
  }
  std::ofstream out(path, std::ios::binary);
  out << encodePng(img);
  if (!out) {
    why = "cannot write " + path;
    return false;
  }
  return true;
}

bool AlogView::renderTimelapse(const std::string& dir, double step, std::string& why,
                               std::ostream& log) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) {
    why = "cannot make " + dir + ": " + ec.message();
    return false;
  }
  logs_.indexUntil(endTime());
  const double t0 = startTime(), t1 = endTime();
  // One view for every frame: the extent of the whole run (unless an image sets it).
  std::optional<SceneBounds> all;
  for (double t = t0; t <= t1 + 1e-9; t += step) {
    seek(t);
    if (auto b = sceneBounds(replay_->scene())) {
      if (!all) all = b;
      all->x_min = std::min(all->x_min, b->x_min), all->x_max = std::max(all->x_max, b->x_max);
      all->y_min = std::min(all->y_min, b->y_min), all->y_max = std::max(all->y_max, b->y_max);
    }
  }
  std::optional<SceneView> view;
  if (!image_) {
    SceneView v = fitView(all, opt_.width, opt_.height);
    v.cx += opt_.pan_x, v.cy += opt_.pan_y, v.mpp /= opt_.zoom > 0 ? opt_.zoom : 1;
    view = v;
  }
  int n = 0;
  for (double t = t0; t <= t1 + 1e-9; t += step, ++n) {
    Image img = frame(t, opt_.width, opt_.height, view);
    if (img.empty()) {
      why = "OSMesa could not render";
      return false;
    }
    char name[64];
    std::snprintf(name, sizeof(name), "frame_%05d.png", n);
    std::ofstream out(std::filesystem::path(dir) / name, std::ios::binary);
    out << encodePng(img);
    if (!out) {
      why = "cannot write into " + dir;
      return false;
    }
  }
  log << "alogview: " << n << " frames (" << doubleToStringX(t0, 2) << " to "
      << doubleToStringX(t1, 2) << " s, every " << doubleToStringX(step, 2) << " s) in " << dir
      << "\n";
  return true;
}

bool AlogView::serve(std::string& why) {
  WebServerOptions o;
  o.bind = opt_.http_bind;
  o.port = opt_.http_port;
  server_ = std::make_unique<WebServer>(o);
  server_->onHttp([this](const HttpRequest& r) { return serveHttp(r); });
  inbox_.listen(*server_);
  if (!server_->start(&why)) {
    server_.reset();
    return false;
  }
  return true;
}

void AlogView::stop() {
  if (server_) server_->stop();
}

void AlogView::tick(double real_now) {
  std::lock_guard<std::mutex> lock(mutex_);
  for (const auto& [client, m] : inbox_.take()) handlePageMessage(client, m);
  const double dt = last_real_ < 0 ? 0 : std::clamp(real_now - last_real_, 0.0, 1.0);
  last_real_ = real_now;
  if (playing_) {
    setTime(time_ + dt * warp_);
    if (time_ >= endTime()) playing_ = false;
    if (measured_since_ < 0) measured_since_ = real_now, measured_from_time_ = time_;
    if (real_now - measured_since_ >= 2) {
      actual_warp_ = (time_ - measured_from_time_) / (real_now - measured_since_);
      measured_since_ = real_now, measured_from_time_ = time_;
    }
  } else {
    measured_since_ = -1;
  }
  // Index a little more each tick, so the first frames come at once and the rest follows.
  if (!logs_.complete()) logs_.indexSome();
  seek(time_);
  sendUpdates(real_now);
}

std::optional<size_t> AlogView::logOf(const std::string& node) const {
  for (size_t i = 0; i < logs_.size(); ++i)
    if (logs_.name(i) == node) return i;
  return std::nullopt;
}

const std::vector<AlogFileIndex::Entry>& AlogView::historyOf(size_t log, const std::string& var) {
  auto key = std::make_pair(log, var);
  auto it = histories_.find(key);
  // A history read before the log was indexed to its end is read again once it is.
  if (it == histories_.end() ||
      (!logs_.log(log).complete() && it->second.size() < logs_.log(log).variables().count(var)))
    it = histories_.insert_or_assign(key, logs_.log(log).scan(var)).first;
  return it->second;
}

void AlogView::handlePageMessage(uint64_t client, const PageMessage& m) {
  const std::string t = pageText(m, "t");
  if (t == "close") {
    clients_.erase(client);
    return;
  }
  if (t == "hello") {
    Client& c = clients_[client];
    c = Client{};
    for (int side = 0; side < 2; ++side) {
      const auto& given = side == 0 ? opt_.left_plot : opt_.right_plot;
      if (given.empty()) continue;
      // VEH:VAR, or VAR of the first log.
      const std::string spec = given.front();
      const size_t colon = spec.find(':');
      c.pane.plot[side][0] = colon == std::string::npos ? logs_.name(0) : spec.substr(0, colon);
      c.pane.plot[side][1] = colon == std::string::npos ? spec : spec.substr(colon + 1);
    }
    if (server_) {
      server_->send(client, helloJson());
      server_->send(client, settingsJson());
      server_->send(client, replayJson(true));
    }
    return;
  }
  auto it = clients_.find(client);
  Client* c = it == clients_.end() ? nullptr : &it->second;
  if (t == "seek") {
    if (auto v = pageNumber(m, "time")) setTime(*v);
  } else if (t == "step") {
    if (auto v = pageNumber(m, "d")) setTime(time_ + *v);
  } else if (t == "play") {
    const std::string on = pageText(m, "on");
    playing_ = on == "toggle" ? !playing_ : on == "true";
    if (playing_ && time_ >= endTime()) setTime(startTime());
  } else if (t == "warp") {
    const std::string dir = pageText(m, "dir");
    if (dir == "up") warp_ = std::min(kMaxWarp, warp_ * 2), playing_ = true;
    if (dir == "down") warp_ = std::max(kMinWarp, warp_ / 2), playing_ = true;
    if (auto v = pageNumber(m, "v")) warp_ = std::clamp(*v, kMinWarp, kMaxWarp);
  } else if (t == "helm" && c) {
    c->pane.helm_node = pageText(m, "node");
    c->pane_changed = true;
  } else if (t == "ipf" && c) {
    c->pane.ipf_node = pageText(m, "node");
    c->ipf_iteration = -2;
    c->pane_changed = true;
  } else if (t == "vars" && c) {
    const std::string op = pageText(m, "op");
    const std::pair<std::string, std::string> v{pageText(m, "node"), pageText(m, "var")};
    auto& vars = c->pane.vars;
    if (op == "set") vars.clear();
    if (op == "del") vars.erase(std::remove(vars.begin(), vars.end(), v), vars.end());
    if ((op == "set" || op == "add") && std::find(vars.begin(), vars.end(), v) == vars.end())
      vars.push_back(v);
    c->pane_changed = true;
  } else if (t == "plot" && c) {
    const int side = pageText(m, "side") == "right" ? 1 : 0;
    c->pane.plot[side][0] = pageText(m, "node");
    c->pane.plot[side][1] = pageText(m, "var");
    c->pane.plot_changed[side] = true;
  } else if (t == "set") {
    std::string why;
    const std::string name = pageText(m, "name"), value = pageText(m, "value");
    if (!replay_->setup().settings.set(name, value, why)) return;
    replay_->scene().settings().set(name, value, why);
    replay_->scene().settingsChanged();
    if (server_) server_->broadcast(settingsJson());
  } else if (t == "view") {
    if (auto view = pageViewOf(m)) page_view_ = view;
  } else if (t == "cmd") {
    const std::string cmd = pageText(m, "c");
    if (cmd == "cycle_active") replay_->scene().cycleActiveVehicle();
    if (cmd == "clear_trails") replay_->scene().resetTrails();
  }
}

void AlogView::sendUpdates(double real_now) {
  if (!server_ || clients_.empty()) return;
  const Scene& scene = replay_->scene();
  const bool status_due = real_now - last_status_ >= 0.25;
  const bool nodes_due = real_now - last_nodes_ >= 1 && !logs_.complete();
  if (status_due) last_status_ = real_now;
  if (nodes_due) last_nodes_ = real_now;
  for (auto& [id, c] : clients_) {
    if (server_->queuedBytes(id) > kMaxQueuedBytes) continue;
    if (c.generation != replay_->generation()) {
      c.generation = replay_->generation();
      c.stream = SceneStream::Client();  // a full scene message: the page drops what it had
    }
    std::string msg = SceneStream::update(scene, time_, c.stream);
    if (!msg.empty()) server_->send(id, std::move(msg));
    if (status_due) {
      server_->send(id, statusJson());
      server_->send(id, replayJson(nodes_due));
    }
    const bool moved = c.sent_time != time_;
    if ((moved && real_now - c.sent_real >= kPaneInterval) || c.pane_changed) {
      c.sent_time = time_;
      c.sent_real = real_now;
      c.pane_changed = false;
      if (!c.pane.helm_node.empty()) server_->send(id, helmJson(c.pane.helm_node));
      if (!c.pane.ipf_node.empty()) {
        if (auto i = logOf(c.pane.ipf_node)) {
          const IpfFrame f = ipfs_[*i]->frameAt(time_ - logs_.shift(*i));
          if (f.iteration != c.ipf_iteration) {
            c.ipf_iteration = f.iteration;
            server_->send(id, ipfJson(c.pane.ipf_node));
          }
        }
      }
      if (!c.pane.vars.empty()) server_->send(id, varsJson(c.pane.vars));
    }
    for (int side = 0; side < 2; ++side) {
      if (!c.pane.plot_changed[side] || c.pane.plot[side][1].empty()) continue;
      c.pane.plot_changed[side] = !logs_.complete();  // again once everything is indexed
      server_->send(id, plotJson(side, c.pane.plot[side][0], c.pane.plot[side][1]));
    }
  }
}

std::string AlogView::helloJson() const {
  std::string j = "{\"t\":\"hello\",\"title\":" + jsonString("alogview");
  j += ",\"outlines\":" + vehicleOutlinesJson();
  j += ",\"buttons\":[],\"actions\":[],\"left\":[],\"right\":[],\"scope\":[],\"commander\":{}";
  j += ",\"infocast\":{\"viewable\":false,\"width\":30,\"height\":75,\"content\":\"appcast\","
       "\"scheme\":\"indigo\"},\"full_screen\":false";
  if (image_) {
    const double zoom = opt_.zoom > 0 ? opt_.zoom : 1;
    j += ",\"view\":{\"cx\":" + jn((image_->x_west + image_->x_east) / 2 + opt_.pan_x) +
         ",\"cy\":" + jn((image_->y_south + image_->y_north) / 2 + opt_.pan_y) +
         ",\"mpp\":" + jn((image_->x_east - image_->x_west) / 1000 / zoom) + "}";
    j += ",\"background\":{\"url\":\"/background.png\",\"x_west\":" + jn(image_->x_west) +
         ",\"x_east\":" + jn(image_->x_east) + ",\"y_south\":" + jn(image_->y_south) +
         ",\"y_north\":" + jn(image_->y_north) + "}";
  }
  return j + "}";
}

std::string AlogView::settingsJson() const {
  return "{\"t\":\"settings\",\"values\":" + pageSettingsJson(replay_->scene().settings()) + "}";
}

std::string AlogView::statusJson() const {
  std::string j = "{\"t\":\"status\",\"time\":" + jt(time_) +
                  ",\"warp\":" + (playing_ ? jn(warp_) : jsonString("paused")) +
                  ",\"active\":" + activeVehicleJson(replay_->scene(), time_);
  return j + ",\"scope\":{}}";
}

std::string AlogView::replayJson(bool with_nodes) const {
  std::string j = "{\"t\":\"replay\",\"time\":" + jt(time_) + ",\"start\":" + jt(startTime()) +
                  ",\"end\":" + jt(endTime()) + ",\"playing\":" + (playing_ ? "true" : "false") +
                  ",\"warp\":" + jn(warp_) + ",\"actual\":" + jn(actual_warp_) +
                  ",\"progress\":" + jn(logs_.progress()) +
                  ",\"complete\":" + (logs_.complete() ? "true" : "false");
  if (with_nodes) {
    j += ",\"nodes\":[";
    for (size_t i = 0; i < logs_.size(); ++i) {
      const AlogFileIndex& log = logs_.log(i);
      j += (i ? ",{" : "{") + std::string("\"name\":") + jsonString(logs_.name(i)) +
           ",\"helm\":" + (helms_[i]->hasHelm() ? "true" : "false") +
           ",\"ipf\":" + (log.entries("BHV_IPF").empty() ? "false" : "true") + ",\"vars\":[";
      bool first = true;
      for (const auto& [name, info] : log.variables()) {
        j += (first ? "[" : ",[") + jsonString(name) + "," + (info.numeric ? "1" : "0") + "]";
        first = false;
      }
      j += "]}";
    }
    j += "]";
  }
  return j + "}";
}

std::string AlogView::helmJson(const std::string& node) {
  auto i = logOf(node);
  if (!i) return "{\"t\":\"helm\",\"node\":" + jsonString(node) + "}";
  const double shift = logs_.shift(*i);
  const double local = time_ - shift;
  HelmTimeline& h = *helms_[*i];
  const HelmTimeline::State s = h.stateAt(local);
  const HelmSummaryState& sum = s.summary;
  // The helm's UTC clock at the present time, for the seconds in each state.
  const double now_utc =
      sum.number("utc_time") + (s.summary_time >= 0 ? local - s.summary_time : 0);
  std::string j =
      "{\"t\":\"helm\",\"node\":" + jsonString(node) + ",\"time\":" + jt(time_) +
      ",\"state\":" + jsonString(s.helm_state) + ",\"iter\":" + jsonString(sum.field("iter")) +
      ",\"ofnum\":" + jsonString(sum.field("ofnum")) +
      ",\"halted\":" + jsonString(sum.field("halted")) +
      ",\"warnings\":" + jsonString(sum.field("warnings")) + ",\"domain\":" +
      jsonString(domainText(sum.field("ivpdomain").empty() ? s.domain : sum.field("ivpdomain")));
  j += ",\"modes\":[";
  const auto modes = sum.modes();
  for (size_t k = 0; k < modes.size(); ++k) j += (k ? "," : "") + jsonString(modes[k]);
  j += "],\"decision\":[";
  for (size_t k = 0; k < sum.decision().size(); ++k)
    j += (k ? ",[" : "[") + jsonString(sum.decision()[k].first) + "," +
         jsonString(sum.decision()[k].second) + "]";
  j += "],\"groups\":{";
  bool first = true;
  for (const std::string& g : HelmSummaryState::groups()) {
    j += (first ? "" : ",") + jsonString(g) + ":[";
    first = false;
    const auto list = sum.behaviors(g);
    for (size_t k = 0; k < list.size(); ++k) {
      const SummaryBehavior& b = list[k];
      const double secs = b.since > 1e6 ? now_utc - b.since : b.since;
      j += (k ? ",{" : "{") + std::string("\"name\":") + jsonString(b.name) +
           ",\"secs\":" + jn(std::max(0.0, secs)) +
           ",\"upd\":" + jsonString(b.updates.empty() ? "n/a" : b.updates) +
           ",\"pwt\":" + jsonString(b.pwt) + ",\"pcs\":" + jsonString(b.pieces) +
           ",\"cpu\":" + jsonString(b.cpu) + "}";
    }
    j += "]";
  }
  j += "}";
  for (const auto& [key, var] :
       {std::pair{"bhv_warnings", "BHV_WARNING"}, std::pair{"bhv_errors", "BHV_ERROR"},
        std::pair{"life", "IVPHELM_LIFE_EVENT"}}) {
    size_t upto = 0, total = 0;
    const auto list = h.recent(var, local, kPaneEvents, &upto, &total);
    j += ",\"" + std::string(key) + "\":{\"upto\":" + std::to_string(upto) +
         ",\"total\":" + std::to_string(total) + ",\"list\":" + events(list, shift) + "}";
  }
  j += ",\"mode_history\":" + events(h.modeHistory(local, kPaneEvents), shift);
  return j + "}";
}

std::string AlogView::ipfJson(const std::string& node) {
  auto i = logOf(node);
  if (!i) return "{\"t\":\"ipf\",\"node\":" + jsonString(node) + "}";
  const double local = time_ - logs_.shift(*i);
  const IpfFrame f = ipfs_[*i]->frameAt(local);
  const HelmTimeline::State s = helms_[*i]->stateAt(local);
  std::string j = "{\"t\":\"ipf\",\"node\":" + jsonString(node) +
                  ",\"iter\":" + std::to_string(f.iteration) +
                  ",\"time\":" + jt(f.time < 0 ? -1 : f.time + logs_.shift(*i)) + ",\"decision\":{";
  bool first = true;
  for (const auto& [var, value] : s.summary.decision()) {
    double d = 0;
    if (!setDoubleOnString(d, value)) continue;
    j += (first ? "" : ",") + jsonString(var) + ":" + jn(d);
    first = false;
  }
  j += "},\"functions\":[";
  for (size_t k = 0; k < f.functions.size(); ++k) j += (k ? "," : "") + sampleJson(f.functions[k]);
  j += "]";
  if (f.collective) j += ",\"collective\":" + sampleJson(*f.collective);
  return j + "}";
}

std::string AlogView::varsJson(const std::vector<std::pair<std::string, std::string>>& vars) {
  std::vector<HistoryRow> past, future;
  for (const auto& [node, var] : vars) {
    auto i = logOf(node);
    if (!i) continue;
    historyRows(logs_.log(*i), historyOf(*i, var), node, logs_.shift(*i), time_, kHistoryRows,
                kHistoryRows, past, future);
  }
  auto byTime = [](const HistoryRow& a, const HistoryRow& b) { return a.time < b.time; };
  std::stable_sort(past.begin(), past.end(), byTime);
  std::stable_sort(future.begin(), future.end(), byTime);
  if (past.size() > kHistoryRows) past.erase(past.begin(), past.end() - kHistoryRows);
  if (future.size() > kHistoryRows) future.resize(kHistoryRows);
  auto rows = [](const std::vector<HistoryRow>& list) {
    std::string out = "[";
    for (size_t k = 0; k < list.size(); ++k) {
      const HistoryRow& r = list[k];
      out += (k ? ",[" : "[") + jt(r.time) + "," + jsonString(r.node) + "," + jsonString(r.var) +
             "," + jsonString(r.source) + "," + jsonString(r.aux) + "," + jsonString(r.value) + "]";
    }
    return out + "]";
  };
  std::string j = "{\"t\":\"vars\",\"time\":" + jt(time_) + ",\"vars\":[";
  for (size_t k = 0; k < vars.size(); ++k)
    j += (k ? ",[" : "[") + jsonString(vars[k].first) + "," + jsonString(vars[k].second) + "]";
  return j + "],\"past\":" + rows(past) + ",\"future\":" + rows(future) + "}";
}

std::string AlogView::plotJson(int side, const std::string& node, const std::string& var) {
  std::string j = "{\"t\":\"plot\",\"side\":" + jsonString(side ? "right" : "left") +
                  ",\"node\":" + jsonString(node) + ",\"var\":" + jsonString(var);
  auto i = logOf(node);
  if (!i) return j + "}";
  const PlotSeries s = plotSeries(logs_.log(*i), historyOf(*i, var), logs_.shift(*i), startTime(),
                                  endTime(), kPlotBuckets);
  auto list = [](const std::vector<double>& v, bool time) {
    std::string out = "[";
    for (size_t k = 0; k < v.size(); ++k) out += (k ? "," : "") + (time ? jt(v[k]) : jn(v[k]));
    return out + "]";
  };
  return j + ",\"min\":" + jn(s.min) + ",\"max\":" + jn(s.max) + ",\"ts\":" + list(s.t, true) +
         ",\"lo\":" + list(s.lo, false) + ",\"hi\":" + list(s.hi, false) + "}";
}

HttpResponse AlogView::serveHttp(const HttpRequest& req) {
  if (req.method != "GET") return {405, "text/plain; charset=utf-8", "GET only", {}};
  if (req.path == "/" || req.path == "/index.html")
    return {200, "text/html; charset=utf-8", replayPage(), {}};
  if (const PageAsset* a = findPageAsset(req.path))
    return {200, std::string(a->content_type), std::string(a->body), {}};
  std::lock_guard<std::mutex> lock(mutex_);
  if (req.path == "/snapshot.png") {
    // The view asked for, else the page's (as pMarineViewer's snapshot), else the start's.
    const SnapshotAsk ask = snapshotAsk(req, page_view_);
    const SceneView v = ask.view ? *ask.view : viewFor(replay_->scene(), ask.w, ask.h);
    Image img = renderer_.render(replay_->scene(), v, ask.w, ask.h, time_);
    if (img.empty()) return {503, "text/plain; charset=utf-8", "OSMesa could not render", {}};
    return {200, "image/png", encodePng(img), {}};
  }
  if (req.path == "/background.png" && image_) return {200, "image/png", image_png_, {}};
  if (req.path == "/state.json") {
    std::string j = "{\"time\":" + jt(time_) + ",\"playing\":" + (playing_ ? "true" : "false") +
                    ",\"warp\":" + jn(warp_) + ",\"start\":" + jt(startTime()) +
                    ",\"end\":" + jt(endTime()) + ",\"progress\":" + jn(logs_.progress()) +
                    ",\"pages\":" + std::to_string(clients_.size()) +
                    ",\"vehicles\":" + vehiclePositionsJson(replay_->scene());
    return {200, "application/json", j + "}", {}};
  }
  return {404, "text/plain; charset=utf-8", "not found: " + req.path, {}};
}
