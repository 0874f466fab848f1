# pXRelay's logic (users guide 4.8): the relay counter and the iterate/post rates it
# reports. apps/pXRelay wires it to MOOS.
add_library(xrelay STATIC RateMeter.cpp Relay.cpp)
target_include_directories(xrelay PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(xrelay PRIVATE project_warnings)
