# The app class is a library so unit tests drive it through InProcessComms.
add_library(pautopoke_app STATIC PAutoPoke.cpp)
target_include_directories(pautopoke_app PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(pautopoke_app PUBLIC mission_control moos_appcast PRIVATE project_warnings)

add_executable(pAutoPoke main.cpp)
target_link_libraries(pAutoPoke PRIVATE pautopoke_app project_warnings)
