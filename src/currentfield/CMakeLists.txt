# uSimCurrent's current field (users guide ch. 63): the field file and the drift lookup at a
# position. apps/uSimCurrent only wires it to MOOS.
add_library(current_field STATIC CurrentField.cpp)
target_include_directories(current_field PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(current_field PUBLIC geometry moos_util PRIVATE project_warnings)
