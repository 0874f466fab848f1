# The app class is a library so unit tests drive it through InProcessComms.
add_library(utermcommand_app STATIC UTermCommand.cpp)
target_include_directories(utermcommand_app PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(utermcommand_app PUBLIC termcommand console moos_app PRIVATE project_warnings)

add_executable(uTermCommand main.cpp)
target_link_libraries(uTermCommand PRIVATE utermcommand_app project_warnings)
