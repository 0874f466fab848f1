// What drawing a scene comes to: primitives in local coordinates (metres) with their colors
// and pixel sizes. SceneDrawing makes them from the scene and its settings, once, in C++; the
// OSMesa renderer draws them into PNGs and the browser page draws the same primitives, sent
// as JSON, on a canvas. So both show the same thing and the page's script stays small.
#pragma once

#include <string>
#include <vector>

#include "SceneColor.h"

struct Primitive {
  enum class Kind {
    Poly,    // closed outline of `xy`, filled when `fill` is visible
    Line,    // open polyline
    Points,  // dots of `width` pixels
    Circle,  // centre xy[0..1], `radius` metres
    Text,    // `text` at xy[0..1], moved `dx`,`dy` pixels (y up)
    Body,    // a vehicle outline `shape` at xy[0..1], `heading` deg, `length` metres
  };
  Kind kind = Kind::Line;
  std::vector<double> xy;  // x0,y0,x1,y1,...
  SceneColor edge{1, 1, 1};
  SceneColor fill{0, 0, 0, true};
  double fill_opacity = 1;
  double edge_opacity = 1;
  double width = 1;  // line width or point size, pixels
  double radius = 0;
  std::string text;
  double dx = 0, dy = 0;
  std::string shape;
  double heading = 0;
  double length = 0;
  double min_pixels = 0;  // a body is drawn at least this long on screen
};

// Items are what a viewer adds, replaces and removes as a whole; lower layers draw first.
struct DrawItem {
  std::string id;
  int layer = 0;
  std::vector<Primitive> prims;
  int max_points = 0;  // trails: points kept when the page appends to the first primitive
};

void appendJson(std::string& out, const Primitive& p);
void appendJson(std::string& out, const DrawItem& item);
// A JSON string literal, quotes included.
void appendJsonString(std::string& out, const std::string& s);
// Centimetres for large values, four significant digits for small ones; 0 if not finite.
void appendJsonNumber(std::string& out, double v);
// The same as a value, for messages built by concatenation.
std::string jsonString(const std::string& s);
std::string jsonNumber(double v);
