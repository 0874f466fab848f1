# The app class is a library so unit tests drive it through InProcessComms.
add_library(pechovar_app STATIC PEchoVar.cpp)
target_include_directories(pechovar_app PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(pechovar_app PUBLIC echovar moos_appcast PRIVATE project_warnings)

add_executable(pEchoVar main.cpp)
target_link_libraries(pEchoVar PRIVATE pechovar_app project_warnings)
