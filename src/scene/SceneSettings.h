// How a scene is drawn and how long its vehicles live: the viewer's BackView, GeoAttributes
// and Vehicles parameters (users guide 46.3, 46.8, 46.9, 46.16.1-3). One table declares every
// setting (name, type, default, one-line doc); the same table applies a ProcessConfig line,
// a run-time toggle from the page, and feeds --help. Names are case-insensitive and '.'
// stands for '_' (the guide writes both `vehicles.name_color` and `vehicles_name_color`).
#pragma once

#include <array>
#include <functional>
#include <optional>
#include <string>
#include <utility>
#include <vector>

// Drawing hints for one kind of object; an empty color or negative size means "the object's
// own hint, else the kind's default".
struct GeoStyle {
  bool viewable = true;
  bool labels = true;
  std::string edge_color, vertex_color, label_color, fill_color;
  double vertex_size = -1;
  double edge_width = -1;
};

struct SceneSettings {
  // ShapeKind order (GeoShapes.h), then the oparea, the drop points and the datum.
  static constexpr int kOpArea = 10, kDropPoint = 11, kKinds = 12;
  std::array<GeoStyle, kKinds> geo;

  // BackView (46.3, 46.16.1).
  double back_shade = 0.55;  // gray level of the background without an image
  bool hash_viewable = false;
  double hash_delta = 100;  // snapped to 50, 100, 200, 500 or 1000
  double hash_shade = 0.65;
  bool tiff_viewable = true;
  std::vector<std::string> tiff_files;
  bool full_screen = false;
  double pan_x = 0, pan_y = 0;  // metres the view centre is moved from the image centre
  double zoom = 1;
  std::optional<std::pair<double, double>> view_center;
  bool datum_viewable = true;
  std::string datum_color = "red";
  double datum_size = 2;
  double marker_scale = 1;
  double marker_edge_width = 1;
  double grid_opaqueness = 0.3;
  std::string drop_point_coords = "as-dropped";
  double drop_point_vertex_size = 2;

  // Vehicles (46.9, 46.16.3).
  bool vehicles_viewable = true;
  std::string vehicles_active_color = "red";
  std::string vehicles_inactive_color = "yellow";
  std::string vehicles_name_color = "white";
  std::string vehicles_name_mode = "names+shortmode";
  double vehicles_shape_scale = 1;
  bool bearing_lines_viewable = true;
  std::string center_view;  // "", "active" or "average"
  bool trails_viewable = true;
  std::string trails_color = "white";
  double trails_point_size = 2;
  int trails_length = 100;
  bool trails_connect_viewable = false;
  double stale_report_thresh = 30;
  double stale_remove_thresh = 30;

  // Applies one setting. A bool also takes "toggle". False (with `why`) for an unknown name
  // or a bad value.
  bool set(const std::string& name, const std::string& value, std::string& why);
  bool known(const std::string& name) const;

  struct Spec {
    std::string name, type, default_text, doc;
    std::function<bool(SceneSettings&, const std::string&)> apply;
  };
  static const std::vector<Spec>& specs();
};

// "polygon_viewable_all" -> "polygon_viewable_all"; "Vehicles.Name_Color" ->
// "vehicles_name_color".
std::string normalSettingName(const std::string& name);
