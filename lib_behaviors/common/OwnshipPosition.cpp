#include "OwnshipPosition.h"

std::optional<XYPoint> ownshipPosition(const InfoBuffer* buffer) {
  if (!buffer) return std::nullopt;
  bool okx = false;
  bool oky = false;
  const double x = buffer->dQuery("NAV_X", okx);
  const double y = buffer->dQuery("NAV_Y", oky);
  if (!okx || !oky) return std::nullopt;
  return XYPoint(x, y);
}

std::optional<XYPoint> ownshipPosition(const InfoBuffer* buffer,
                                       const std::function<void(const std::string&)>& warn) {
  std::optional<XYPoint> position = ownshipPosition(buffer);
  if (!position) warn("No ownship X/Y info in info_buffer.");
  return position;
}
