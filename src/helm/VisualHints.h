// A behavior's `visual_hints` (colors and sizes for viewers), applied to the geometry it
// posts (VIEW_POINT, VIEW_SEGLIST, ...).
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "XYObject.h"

class VisualHints {
 public:
  // Adds "name=value, name=value" (repeatable; a later hint of a name wins). False, adding
  // nothing, when an item is not name=value.
  bool set(const std::string& spec);
  // Applies the hints named `prefix`<name>, with the prefix removed ("" applies the
  // unprefixed ones): `color` means vertex_color and `lcolor` label_color, as in
  // "nextpt_color" and "nextpt_lcolor". Names the object does not know are skipped.
  void apply(XYObject& obj, const std::string& prefix = "") const;
  // The value of a hint, "" when unset.
  std::string get(const std::string& name) const;

 private:
  std::vector<std::pair<std::string, std::string>> m_hints;
};
