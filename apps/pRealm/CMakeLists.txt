# The app class is a library so unit tests drive it through InProcessComms.
add_library(prealm_app STATIC PRealm.cpp)
target_include_directories(prealm_app PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(prealm_app PUBLIC realm moos_appcast PRIVATE moos_scope project_warnings)

add_executable(pRealm main.cpp)
target_link_libraries(pRealm PRIVATE prealm_app project_warnings)
