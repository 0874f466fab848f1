# The convoy behavior (guide ch. 43), under both names missions use. Its marker tail and
# speed policy are a library of their own for unit tests.
add_library(convoy_core STATIC ConvoyPolicy.cpp ConvoyTail.cpp)
target_include_directories(convoy_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(convoy_core PUBLIC geometry moos_util PRIVATE project_warnings)
foreach(name BHV_ConvoyV21 BHV_Convoy)
  moos_behavior(${name} BHV_ConvoyV21.cpp)
  target_link_libraries(${name} PRIVATE convoy_core)
endforeach()
