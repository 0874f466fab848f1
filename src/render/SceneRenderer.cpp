#include "SceneRenderer.h"

#include <GL/osmesa.h>
// osmesa.h brings GL/gl.h.
#include <algorithm>
#include <cmath>

#include "SceneDrawing.h"
#include "VehicleShapes.h"

struct SceneRenderer::Impl {
  OSMesaContext ctx = nullptr;
  std::vector<uint8_t> buffer;
  std::shared_ptr<const GeoImage> background;
  GLuint texture = 0;
  bool texture_stale = true;

  ~Impl() {
    if (ctx) OSMesaDestroyContext(ctx);
  }
  bool makeCurrent(int w, int h) {
    // RGBA, 8 stencil bits for filling concave polygons.
    if (!ctx) ctx = OSMesaCreateContextExt(OSMESA_RGBA, 0, 8, 0, nullptr);
    if (!ctx) return false;
    buffer.assign(static_cast<size_t>(w) * h * 4, 0);
    return OSMesaMakeCurrent(ctx, buffer.data(), GL_UNSIGNED_BYTE, w, h);
  }
};

namespace {

void color(const SceneColor& c, double alpha) {
  glColor4d(c.r, c.g, c.b, std::clamp(alpha, 0.0, 1.0));
}

// Any simple polygon: the triangle fan inverts stencil bits, then the inside is painted.
void fillPolygon(const std::vector<double>& xy, const SceneColor& c, double alpha) {
  if (xy.size() < 6) return;
  double x0 = xy[0], x1 = xy[0], y0 = xy[1], y1 = xy[1];
  // The stencil is all zero here: cleared with the picture, and the cover pass below sets
  // every pixel it covers back to zero.
  glEnable(GL_STENCIL_TEST);
  glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
  glStencilFunc(GL_ALWAYS, 0, 1);
  glStencilOp(GL_KEEP, GL_KEEP, GL_INVERT);
  glBegin(GL_TRIANGLE_FAN);
  for (size_t i = 0; i + 1 < xy.size(); i += 2) {
    glVertex2d(xy[i], xy[i + 1]);
    x0 = std::min(x0, xy[i]), x1 = std::max(x1, xy[i]);
    y0 = std::min(y0, xy[i + 1]), y1 = std::max(y1, xy[i + 1]);
  }
  glEnd();
  glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
  glStencilFunc(GL_EQUAL, 1, 1);
  glStencilOp(GL_ZERO, GL_ZERO, GL_ZERO);
  color(c, alpha);
  glRectd(x0, y0, x1, y1);
  glDisable(GL_STENCIL_TEST);
}

void strokeLine(const std::vector<double>& xy, bool closed, const SceneColor& c, double alpha,
                double width) {
  if (c.invisible || width <= 0 || xy.size() < 4) return;
  glLineWidth(static_cast<float>(width));
  color(c, alpha);
  glBegin(closed ? GL_LINE_LOOP : GL_LINE_STRIP);
  for (size_t i = 0; i + 1 < xy.size(); i += 2) glVertex2d(xy[i], xy[i + 1]);
  glEnd();
}

std::vector<double> circlePoints(double cx, double cy, double r) {
  std::vector<double> xy;
  for (int i = 0; i < 72; ++i) {
    const double a = 2 * M_PI * i / 72;
    xy.push_back(cx + r * std::cos(a));
    xy.push_back(cy + r * std::sin(a));
  }
  return xy;
}

void drawPrimitive(const Primitive& p, double mpp) {
  using K = Primitive::Kind;
  switch (p.kind) {
    case K::Poly:
      if (!p.fill.invisible) fillPolygon(p.xy, p.fill, p.fill_opacity);
      strokeLine(p.xy, true, p.edge, p.edge_opacity, p.width);
      break;
    case K::Line:
      strokeLine(p.xy, false, p.edge, p.edge_opacity, p.width);
      break;
    case K::Points:
      if (p.edge.invisible || p.width <= 0) break;
      glPointSize(static_cast<float>(p.width));
      color(p.edge, p.edge_opacity);
      glBegin(GL_POINTS);
      for (size_t i = 0; i + 1 < p.xy.size(); i += 2) glVertex2d(p.xy[i], p.xy[i + 1]);
      glEnd();
      break;
    case K::Circle: {
      if (p.xy.size() < 2) break;
      const std::vector<double> xy = circlePoints(p.xy[0], p.xy[1], p.radius);
      if (!p.fill.invisible) fillPolygon(xy, p.fill, p.fill_opacity);
      strokeLine(xy, true, p.edge, p.edge_opacity, p.width);
      break;
    }
    case K::Body: {
      if (p.xy.size() < 2) break;
      const double len = std::max(p.length, p.min_pixels * mpp);
      const double a = p.heading * M_PI / 180;
      std::vector<double> xy;
      for (const auto& [bx, by] : vehicleOutline(p.shape)) {
        // Body +y is the bow; compass heading turns clockwise from north.
        xy.push_back(p.xy[0] + len * (bx * std::cos(a) + by * std::sin(a)));
        xy.push_back(p.xy[1] + len * (-bx * std::sin(a) + by * std::cos(a)));
      }
      fillPolygon(xy, p.fill, p.fill_opacity);
      strokeLine(xy, true, p.edge, 1, 1);
      break;
    }
    case K::Text:
      break;  // the page draws text; docs/scene-and-rendering.md
  }
}

void drawHash(const SceneSettings& s, double x0, double x1, double y0, double y1) {
  if (!s.hash_viewable || s.hash_delta <= 0) return;
  const double d = s.hash_delta;
  if ((x1 - x0) / d > 400 || (y1 - y0) / d > 400) return;
  glLineWidth(1);
  glColor4d(s.hash_shade, s.hash_shade, s.hash_shade, 1);
  glBegin(GL_LINES);
  for (double x = std::floor(x0 / d) * d; x <= x1; x += d) glVertex2d(x, y0), glVertex2d(x, y1);
  for (double y = std::floor(y0 / d) * d; y <= y1; y += d) glVertex2d(x0, y), glVertex2d(x1, y);
  glEnd();
}

}  // namespace

SceneRenderer::SceneRenderer() : impl_(std::make_unique<Impl>()) {}
SceneRenderer::~SceneRenderer() = default;

void SceneRenderer::setBackground(std::shared_ptr<const GeoImage> image) {
  impl_->background = std::move(image);
  impl_->texture_stale = true;
}

Image SceneRenderer::render(const Scene& scene, const SceneView& view, int width, int height,
                            double now) {
  return render(drawScene(scene, now), scene.settings(), view, width, height);
}

Image SceneRenderer::render(const std::vector<DrawItem>& items, const SceneSettings& s,
                            const SceneView& view, int width, int height) {
  width = std::clamp(width, 1, 8192);
  height = std::clamp(height, 1, 8192);
  if (!impl_->makeCurrent(width, height)) return Image();
  const double x0 = view.cx - view.mpp * width / 2, x1 = view.cx + view.mpp * width / 2;
  const double y0 = view.cy - view.mpp * height / 2, y1 = view.cy + view.mpp * height / 2;
  glViewport(0, 0, width, height);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glOrtho(x0, x1, y0, y1, -1, 1);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glClearColor(static_cast<float>(s.back_shade), static_cast<float>(s.back_shade),
               static_cast<float>(s.back_shade), 1);
  glClearStencil(0);
  glClear(GL_COLOR_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
  glEnable(GL_BLEND);
  glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);

  const GeoImage* bg = impl_->background.get();
  if (bg && s.tiff_viewable && !bg->image.empty()) {
    if (impl_->texture_stale || !impl_->texture) {
      if (!impl_->texture) glGenTextures(1, &impl_->texture);
      glBindTexture(GL_TEXTURE_2D, impl_->texture);
      glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
      glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
      glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
      glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
      glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
      glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, bg->image.width, bg->image.height, 0, GL_RGBA,
                   GL_UNSIGNED_BYTE, bg->image.rgba.data());
      impl_->texture_stale = false;
    }
    glEnable(GL_TEXTURE_2D);
    glBindTexture(GL_TEXTURE_2D, impl_->texture);
    glColor4d(1, 1, 1, 1);
    glBegin(GL_QUADS);  // image rows run north to south
    glTexCoord2d(0, 1), glVertex2d(bg->x_west, bg->y_south);
    glTexCoord2d(1, 1), glVertex2d(bg->x_east, bg->y_south);
    glTexCoord2d(1, 0), glVertex2d(bg->x_east, bg->y_north);
    glTexCoord2d(0, 0), glVertex2d(bg->x_west, bg->y_north);
    glEnd();
    glDisable(GL_TEXTURE_2D);
  }
  drawHash(s, x0, x1, y0, y1);
  for (const DrawItem& item : items)
    for (const Primitive& p : item.prims) drawPrimitive(p, view.mpp);
  if (s.datum_viewable) {
    glPointSize(static_cast<float>(s.datum_size * 2));
    color(colorOr(s.datum_color, {1, 0, 0}), 1);
    glBegin(GL_POINTS);
    glVertex2d(0, 0);
    glEnd();
  }
  glFinish();
  // GL rows run bottom to top.
  Image img(width, height);
  const size_t row = static_cast<size_t>(width) * 4;
  for (int y = 0; y < height; ++y)
    std::copy_n(impl_->buffer.data() + (height - 1 - y) * row, row, img.rgba.data() + y * row);
  for (size_t i = 3; i < img.rgba.size(); i += 4) img.rgba[i] = 255;
  return img;
}
