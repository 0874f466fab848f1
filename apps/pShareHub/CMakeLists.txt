# The tcpq hub for pShare where multicast is not available (docs/pshare.md).
add_executable(pShareHub main.cpp)
target_link_libraries(pShareHub PRIVATE moos_share_net Threads::Threads project_warnings)
