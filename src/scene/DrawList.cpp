#include "DrawList.h"

#include <cmath>
#include <cstdio>

namespace {

const char* kindText(Primitive::Kind k) {
  switch (k) {
    case Primitive::Kind::Poly:
      return "poly";
    case Primitive::Kind::Line:
      return "line";
    case Primitive::Kind::Points:
      return "pts";
    case Primitive::Kind::Circle:
      return "circ";
    case Primitive::Kind::Text:
      return "text";
    case Primitive::Kind::Body:
      return "body";
  }
  return "line";
}

void field(std::string& out, const char* name) {
  out += ",\"";
  out += name;
  out += "\":";
}

}  // namespace

void appendJsonNumber(std::string& out, double v) {
  if (!std::isfinite(v)) {
    out += "0";
    return;
  }
  // Centimetres are plenty for positions; %.6g keeps small values exact enough.
  char buf[32];
  const double r = std::round(v * 100) / 100;
  if (std::fabs(r - v) < 1e-9 || std::fabs(v) >= 1)
    std::snprintf(buf, sizeof buf, "%.10g", r);
  else
    std::snprintf(buf, sizeof buf, "%.4g", v);
  out += buf;
}

std::string jsonString(const std::string& s) {
  std::string out;
  appendJsonString(out, s);
  return out;
}

std::string jsonNumber(double v) {
  std::string out;
  appendJsonNumber(out, v);
  return out;
}

void appendJsonString(std::string& out, const std::string& s) {
  out += '"';
  for (unsigned char c : s) {
    if (c == '"' || c == '\\') {
      out += '\\';
      out += static_cast<char>(c);
    } else if (c < 0x20) {
      char buf[8];
      std::snprintf(buf, sizeof buf, "\\u%04x", c);
      out += buf;
    } else {
      out += static_cast<char>(c);
    }
  }
  out += '"';
}

void appendJson(std::string& out, const Primitive& p) {
  out += "{\"k\":\"";
  out += kindText(p.kind);
  out += "\",\"p\":[";
  for (size_t i = 0; i < p.xy.size(); ++i) {
    if (i) out += ',';
    appendJsonNumber(out, p.xy[i]);
  }
  out += ']';
  if (!p.edge.invisible) {
    field(out, "e");
    appendJsonString(out, p.edge.hex());
    if (p.edge_opacity < 1) {
      field(out, "ea");
      appendJsonNumber(out, p.edge_opacity);
    }
  }
  if (!p.fill.invisible) {
    field(out, "f");
    appendJsonString(out, p.fill.hex());
    field(out, "fa");
    appendJsonNumber(out, p.fill_opacity);
  }
  if (p.width != 1) {
    field(out, "w");
    appendJsonNumber(out, p.width);
  }
  if (p.kind == Primitive::Kind::Circle) {
    field(out, "r");
    appendJsonNumber(out, p.radius);
  }
  if (p.kind == Primitive::Kind::Text) {
    field(out, "t");
    appendJsonString(out, p.text);
    field(out, "dx");
    appendJsonNumber(out, p.dx);
    field(out, "dy");
    appendJsonNumber(out, p.dy);
  }
  if (p.kind == Primitive::Kind::Body) {
    field(out, "s");
    appendJsonString(out, p.shape);
    field(out, "h");
    appendJsonNumber(out, p.heading);
    field(out, "len");
    appendJsonNumber(out, p.length);
    field(out, "min");
    appendJsonNumber(out, p.min_pixels);
  }
  out += '}';
}

void appendJson(std::string& out, const DrawItem& item) {
  out += "{\"l\":";
  out += std::to_string(item.layer);
  if (item.max_points > 0) out += ",\"max\":" + std::to_string(item.max_points);
  out += ",\"p\":[";
  for (size_t i = 0; i < item.prims.size(); ++i) {
    if (i) out += ',';
    appendJson(out, item.prims[i]);
  }
  out += "]}";
}
