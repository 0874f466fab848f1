# The app class is a library so unit tests drive it through InProcessComms.
add_library(isay_app STATIC ISay.cpp)
target_include_directories(isay_app PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(isay_app PUBLIC say moos_appcast PRIVATE project_warnings)

add_executable(iSay main.cpp)
target_link_libraries(iSay PRIVATE isay_app project_warnings)
