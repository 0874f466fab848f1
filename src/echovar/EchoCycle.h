// The echo cycle check of users guide 57.2.1: echo lines that lead from a variable back to
// itself (NAV_Y -> NAV_YY -> FOOBAR -> NAV_Y) would post forever, so pEchoVar refuses to
// run at all when its echoes hold one.
#pragma once

#include <optional>
#include <string>
#include <utility>
#include <vector>

// The first cycle found among the source -> target edges, as its variables in order with
// the first repeated at the end ("A", "B", "A"); nothing if there is none.
std::optional<std::vector<std::string>> findEchoCycle(
    const std::vector<std::pair<std::string, std::string>>& edges);
