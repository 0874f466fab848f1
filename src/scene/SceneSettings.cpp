#include "SceneSettings.h"

#include <algorithm>
#include <cmath>

#include "MBUtils.h"
#include "SceneColor.h"

namespace {

using Spec = SceneSettings::Spec;

const char* const kGeoNames[SceneSettings::kKinds] = {
    "point",  "polygon",     "seglist",     "seglr", "circle", "vector",
    "marker", "range_pulse", "comms_pulse", "grid",  "oparea", "drop_point"};

bool setBool(bool& target, const std::string& v) {
  if (MOOSStrCmp(stripBlankEnds(v), "toggle")) {
    target = !target;
    return true;
  }
  return setBooleanOnString(target, stripBlankEnds(v));
}

Spec boolSpec(const std::string& name, bool SceneSettings::*m, bool def, const std::string& doc) {
  return {name, "bool", def ? "true" : "false", doc,
          [m](SceneSettings& s, const std::string& v) { return setBool(s.*m, v); }};
}

Spec numSpec(const std::string& name, double SceneSettings::*m, double lo, double hi,
             const std::string& def, const std::string& doc) {
  return {name, "double [" + doubleToStringX(lo, 2) + "," + doubleToStringX(hi, 2) + "]", def, doc,
          [m, lo, hi](SceneSettings& s, const std::string& v) {
            double d = 0;
            if (!setDoubleOnString(d, stripBlankEnds(v)) || !std::isfinite(d)) return false;
            // Out-of-range values are clipped, as the original's menus clip them.
            s.*m = std::clamp(d, lo, hi);
            return true;
          }};
}

Spec colorSpec(const std::string& name, std::string SceneSettings::*m, const std::string& def,
               const std::string& doc) {
  return {name, "color", def, doc, [m](SceneSettings& s, const std::string& v) {
            if (!isColor(v)) return false;
            s.*m = stripBlankEnds(v);
            return true;
          }};
}

Spec choiceSpec(const std::string& name, std::string SceneSettings::*m,
                std::vector<std::string> choices, const std::string& def, const std::string& doc) {
  std::string type;
  for (const auto& c : choices) type += (type.empty() ? "" : "|") + c;
  return {name, type, def, doc, [m, choices](SceneSettings& s, const std::string& v) {
            const std::string c = tolower(stripBlankEnds(v));
            for (const auto& ok : choices)
              if (c == ok) {
                s.*m = c;
                return true;
              }
            return false;
          }};
}

// The per-kind GeoAttributes: <kind>_viewable_all, <kind>_viewable_labels and the drawing
// hints the original also takes per kind (kilo's seglist_edge_width, point_vertex_size).
void addGeoSpecs(std::vector<Spec>& out) {
  for (int k = 0; k < SceneSettings::kKinds; ++k) {
    const std::string n = kGeoNames[k];
    auto style = [k](SceneSettings& s) -> GeoStyle& { return s.geo[k]; };
    out.push_back({n + "_viewable_all", "bool", "true", "draw " + n + " objects",
                   [style](SceneSettings& s, const std::string& v) {
                     return setBool(style(s).viewable, v);
                   }});
    out.push_back(
        {n + "_viewable_labels", "bool", "true", "draw the labels of " + n + " objects",
         [style](SceneSettings& s, const std::string& v) { return setBool(style(s).labels, v); }});
    for (const char* which : {"edge_color", "vertex_color", "label_color", "fill_color"}) {
      const std::string w = which;
      out.push_back({n + "_" + w, "color", "", w + " of " + n + " objects without their own",
                     [style, w](SceneSettings& s, const std::string& v) {
                       if (!isColor(v)) return false;
                       GeoStyle& g = style(s);
                       std::string& t = w == "edge_color"     ? g.edge_color
                                        : w == "vertex_color" ? g.vertex_color
                                        : w == "label_color"  ? g.label_color
                                                              : g.fill_color;
                       t = stripBlankEnds(v);
                       return true;
                     }});
    }
    for (const char* which : {"vertex_size", "edge_width", "edge_size"}) {
      const std::string w = which;
      out.push_back({n + "_" + w, "double [0,100]", "", w + " (pixels) of " + n + " objects",
                     [style, w](SceneSettings& s, const std::string& v) {
                       double d = 0;
                       if (!setNonNegDoubleOnString(d, stripBlankEnds(v))) return false;
                       (w == "vertex_size" ? style(s).vertex_size : style(s).edge_width) =
                           std::min(d, 100.0);
                       return true;
                     }});
    }
  }
}

std::vector<Spec> buildSpecs() {
  using S = SceneSettings;
  std::vector<Spec> v;
  addGeoSpecs(v);
  // BackView.
  v.push_back(numSpec("back_shade", &S::back_shade, 0, 1, "0.55", "background gray level"));
  v.push_back(boolSpec("hash_viewable", &S::hash_viewable, false, "draw the hash marks"));
  v.push_back(boolSpec("hash_view", &S::hash_viewable, false, "same as hash_viewable"));
  v.push_back({"hash_delta", "50|100|200|500|1000", "100", "hash mark spacing (m), snapped",
               [](S& s, const std::string& val) {
                 double d = 0;
                 if (!setPosDoubleOnString(d, stripBlankEnds(val))) return false;
                 double best = 50;
                 for (double c : {50.0, 100.0, 200.0, 500.0, 1000.0})
                   if (std::fabs(c - d) < std::fabs(best - d)) best = c;
                 s.hash_delta = best;
                 return true;
               }});
  v.push_back(numSpec("hash_shade", &S::hash_shade, 0, 1, "0.65", "hash mark gray level"));
  v.push_back(boolSpec("tiff_viewable", &S::tiff_viewable, true, "draw the background image"));
  v.push_back({"tiff_file", "file", "", "background image (repeatable; its .info beside it)",
               [](S& s, const std::string& val) {
                 if (stripBlankEnds(val).empty()) return false;
                 s.tiff_files.push_back(stripBlankEnds(val));
                 return true;
               }});
  v.push_back({"tiff_file_b", "file", "", "a second background image (deprecated)",
               [](S& s, const std::string& val) {
                 if (stripBlankEnds(val).empty()) return false;
                 s.tiff_files.push_back(stripBlankEnds(val));
                 return true;
               }});
  v.push_back({"tiff_type", "string", "", "unsupported by the original; accepted, ignored",
               [](S&, const std::string&) { return true; }});
  v.push_back(boolSpec("full_screen", &S::full_screen, false, "start with the map alone"));
  v.push_back(numSpec("set_pan_x", &S::pan_x, -1e7, 1e7, "0", "pan (m) right of the image centre"));
  v.push_back(numSpec("set_pan_y", &S::pan_y, -1e7, 1e7, "0", "pan (m) up from the image centre"));
  v.push_back(numSpec("zoom", &S::zoom, 0.001, 1000, "1", "zoom factor (1 = fit the image)"));
  v.push_back({"view_center", "x,y", "0,0", "local point at the view centre",
               [](S& s, const std::string& val) {
                 std::vector<std::string> p = parseString(val, ',');
                 double x = 0, y = 0;
                 if (p.size() != 2 || !setDoubleOnString(x, stripBlankEnds(p[0])) ||
                     !setDoubleOnString(y, stripBlankEnds(p[1])))
                   return false;
                 s.view_center = std::make_pair(x, y);
                 return true;
               }});
  v.push_back(boolSpec("datum_viewable", &S::datum_viewable, true, "draw the datum (0,0)"));
  v.push_back(colorSpec("datum_color", &S::datum_color, "red", "datum color"));
  v.push_back(numSpec("datum_size", &S::datum_size, 1, 10, "2", "datum size (pixels)"));
  v.push_back(numSpec("marker_scale", &S::marker_scale, 0.1, 100, "1", "marker scale factor"));
  v.push_back(numSpec("marker_edge_width", &S::marker_edge_width, 1, 10, "1", "marker edge width"));
  v.push_back(numSpec("grid_viewable_opaqueness", &S::grid_opaqueness, 0, 1, "0.3",
                      "opacity of grid cells"));
  v.push_back(choiceSpec("drop_point_coords", &S::drop_point_coords,
                         {"as-dropped", "local-grid", "lat-lon"}, "as-dropped",
                         "coordinates shown with drop points"));
  v.push_back(numSpec("drop_point_vertex_size", &S::drop_point_vertex_size, 1, 20, "2",
                      "drop point size (pixels)"));
  // Vehicles.
  v.push_back(boolSpec("vehicles_viewable", &S::vehicles_viewable, true, "draw the vehicles"));
  v.push_back(colorSpec("vehicles_active_color", &S::vehicles_active_color, "red",
                        "color of the active vehicle"));
  v.push_back(colorSpec("vehicles_inactive_color", &S::vehicles_inactive_color, "yellow",
                        "color of the other vehicles"));
  v.push_back(colorSpec("vehicles_name_color", &S::vehicles_name_color, "white",
                        "color of the vehicle labels"));
  v.push_back(choiceSpec("vehicles_name_mode", &S::vehicles_name_mode,
                         {"names", "names+mode", "names+shortmode", "names+depth", "off"},
                         "names+shortmode", "what the vehicle label shows"));
  v.push_back(choiceSpec("vehicles_name_viewable", &S::vehicles_name_mode,
                         {"names", "names+mode", "names+shortmode", "names+depth", "off"},
                         "names+shortmode", "same as vehicles_name_mode"));
  v.push_back(numSpec("vehicles_shape_scale", &S::vehicles_shape_scale, 0.1, 100, "1",
                      "vehicle size factor"));
  v.push_back(numSpec("vehicle_shape_scale", &S::vehicles_shape_scale, 0.1, 100, "1",
                      "same as vehicles_shape_scale"));
  v.push_back(
      boolSpec("bearing_lines_viewable", &S::bearing_lines_viewable, true, "draw bearing lines"));
  v.push_back(choiceSpec("center_view", &S::center_view, {"active", "average"}, "",
                         "keep the active vehicle or the vehicles' average centred"));
  v.push_back(boolSpec("trails_viewable", &S::trails_viewable, true, "draw vehicle trails"));
  v.push_back(colorSpec("trails_color", &S::trails_color, "white", "trail color"));
  v.push_back(colorSpec("trail_color", &S::trails_color, "white", "same as trails_color"));
  v.push_back(
      numSpec("trails_point_size", &S::trails_point_size, 1, 10, "2", "trail point size (pixels)"));
  v.push_back({"trails_length", "int [0,10000]", "100", "trail points kept per vehicle",
               [](S& s, const std::string& val) {
                 int n = 0;
                 if (!setIntOnString(n, stripBlankEnds(val))) return false;
                 s.trails_length = std::clamp(n, 0, 10000);
                 return true;
               }});
  v.push_back(boolSpec("trails_connect_viewable", &S::trails_connect_viewable, false,
                       "join trail points with lines"));
  v.push_back(numSpec("stale_report_thresh", &S::stale_report_thresh, 0, 1e9, "30",
                      "seconds without a report before a vehicle is labelled stale"));
  v.push_back(numSpec("stale_remove_thresh", &S::stale_remove_thresh, 0, 1e9, "30",
                      "further seconds before a simulated stale vehicle is removed"));
  return v;
}

}  // namespace

std::string normalSettingName(const std::string& name) {
  return findReplace(tolower(stripBlankEnds(name)), ".", "_");
}

const std::vector<SceneSettings::Spec>& SceneSettings::specs() {
  static const std::vector<Spec> table = buildSpecs();
  return table;
}

bool SceneSettings::known(const std::string& name) const {
  const std::string n = normalSettingName(name);
  for (const Spec& s : specs())
    if (s.name == n) return true;
  return false;
}

bool SceneSettings::set(const std::string& name, const std::string& value, std::string& why) {
  const std::string n = normalSettingName(name);
  for (const Spec& s : specs()) {
    if (s.name != n) continue;
    if (s.apply(*this, value)) return true;
    why = "bad value for " + n + " (" + s.type + "): " + value;
    return false;
  }
  why = "unknown setting: " + name;
  return false;
}
