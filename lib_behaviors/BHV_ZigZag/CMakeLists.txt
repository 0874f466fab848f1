moos_behavior(BHV_ZigZag BHV_ZigZag.cpp)
target_link_libraries(BHV_ZigZag PRIVATE geometry)
