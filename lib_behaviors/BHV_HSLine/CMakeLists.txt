moos_behavior(BHV_HSLine BHV_HSLine.cpp)
target_link_libraries(BHV_HSLine PRIVATE geometry)
