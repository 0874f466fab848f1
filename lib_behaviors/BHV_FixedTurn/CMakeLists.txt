# The turn schedule and the measure of a turn, a library of their own for unit tests.
add_library(fixed_turn_core STATIC TurnSchedule.cpp TurnProgress.cpp)
target_include_directories(fixed_turn_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(fixed_turn_core PUBLIC helm geometry PRIVATE project_warnings)
moos_behavior(BHV_FixedTurn BHV_FixedTurn.cpp)
target_link_libraries(BHV_FixedTurn PRIVATE fixed_turn_core)
