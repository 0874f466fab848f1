# The app class is a library of its own so unit tests drive it through InProcessComms and
# the in-process share transport (tests/unit/share/test_pshare_app.cpp).
add_library(pshare_app STATIC PShare.cpp)
target_include_directories(pshare_app PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(pshare_app PUBLIC moos_share_net moos_appcast PRIVATE project_warnings)

add_executable(pShare main.cpp)
target_link_libraries(pShare PRIVATE pshare_app project_warnings)
