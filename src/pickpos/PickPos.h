// What pickpos prints (users guide ch. 20 missions' init_field.sh; the original's outputs in
// ../shared/spec/original-samples/pickpos.md): one line per vehicle.
//   positions  "x=2.9,y=-34.2" random in the polygon, at least `buffer` apart (or lines of
//              the position file, picked at random); with a heading "...,heading=124";
//   names      the fixed list in order (or the given list), wrapping; -r from its end;
//   colors     likewise;
//   speeds     uniform in [min, max];
//   groups     the given list in turn with ":alt", else in blocks (first part of the fleet
//              the first group, and so on).
// Numbers are snapped (psnap, hsnap, ssnap) and printed without trailing zeros.
#pragma once

#include <optional>
#include <random>
#include <string>
#include <vector>

#include "PickPosOptions.h"

// Nothing, with `error` set, when the polygon or position file is unusable or the positions
// cannot be placed `buffer` apart in max_tries tries each.
std::optional<std::vector<std::string>> pickLines(const PickPosOptions& options, std::mt19937& rng,
                                                  std::string& error);
