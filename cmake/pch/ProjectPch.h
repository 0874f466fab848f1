// Precompiled once for the project's libraries and plugins (cmake/ProjectPch.cmake): the
// standard headers nearly every source file includes. Parsing them was about a third of the
// time of a typical translation unit (2.0 s against 1.3 s with this header precompiled).
#pragma once

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <deque>
#include <functional>
#include <iostream>
#include <list>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <set>
#include <sstream>
#include <string>
#include <thread>
#include <utility>
#include <vector>
