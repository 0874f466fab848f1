// The fixed vehicle names and colors pickpos hands out (the original 24.8's lists, in its
// order, ../shared/spec/original-samples/pickpos.md): the n-th vehicle gets the n-th entry,
// wrapping around at the end.
#pragma once

#include <string>
#include <vector>

const std::vector<std::string>& fleetNames();   // abe, ben, cal, ... (52)
const std::vector<std::string>& fleetColors();  // yellow, red, dodger_blue, ... (30)
