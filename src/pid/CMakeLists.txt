# pMarinePIDV22's controllers: scalar PID and the heading/speed/depth controller.
add_library(marine_pid STATIC MarinePIDController.cpp ScalarPID.cpp)
target_include_directories(marine_pid PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(marine_pid PUBLIC geometry PRIVATE project_warnings)
