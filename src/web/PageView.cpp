#include "PageView.h"

#include <algorithm>

SceneView PageView::at(int width, int height) const {
  SceneView v = view;
  if (w > 0 && h > 0 && width > 0 && height > 0)
    v.mpp *= std::max(double(w) / width, double(h) / height);
  return v;
}

std::optional<PageView> pageViewOf(const PageMessage& m) {
  auto cx = pageNumber(m, "cx"), cy = pageNumber(m, "cy"), mpp = pageNumber(m, "mpp");
  if (!cx || !cy || !mpp || *mpp <= 0) return std::nullopt;
  PageView p;
  p.view = SceneView{*cx, *cy, *mpp};
  p.w = static_cast<int>(pageNumber(m, "w").value_or(0));
  p.h = static_cast<int>(pageNumber(m, "h").value_or(0));
  return p;
}

SnapshotAsk snapshotAsk(const HttpRequest& req, const std::optional<PageView>& page) {
  SnapshotAsk ask;
  ask.w = static_cast<int>(std::clamp(queryNumber(req, "w").value_or(800), 16.0, 4096.0));
  ask.h = static_cast<int>(std::clamp(queryNumber(req, "h").value_or(600), 16.0, 4096.0));
  const auto cx = queryNumber(req, "cx"), cy = queryNumber(req, "cy"),
             mpp = queryNumber(req, "mpp");
  if (cx && cy && mpp && *mpp > 0)
    ask.view = SceneView{*cx, *cy, *mpp};
  else if (page)
    ask.view = page->at(ask.w, ask.h);
  return ask;
}
