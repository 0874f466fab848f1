// Boost.Process v2 (1.81) does not link header-only once process_environment is used
// (boostorg/process#312), so its sources are compiled once, here (DEPENDENCIES.md §5).
#include <boost/process/v2/src.hpp>
