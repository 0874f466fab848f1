// Precompiled once for every test executable (cmake/ProjectTesting.cmake): Boost.Test, the
// heaviest header each test file includes, and the standard headers nearly all of them use.
#pragma once

#include <boost/test/unit_test.hpp>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <sstream>
#include <string>
#include <vector>
