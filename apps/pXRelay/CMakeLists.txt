# The app class is a library so unit tests drive it through InProcessComms.
add_library(pxrelay_app STATIC PXRelay.cpp)
target_include_directories(pxrelay_app PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(pxrelay_app PUBLIC xrelay moos_app moos_util PRIVATE project_warnings)

add_executable(pXRelay main.cpp)
target_link_libraries(pXRelay PRIVATE pxrelay_app project_warnings)
