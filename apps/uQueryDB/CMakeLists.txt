# The app class is a library so unit tests drive it through InProcessComms.
add_library(uquerydb_app STATIC UQueryDB.cpp)
target_include_directories(uquerydb_app PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(uquerydb_app PUBLIC querydb moos_appcast PRIVATE project_warnings)

add_executable(uQueryDB main.cpp)
target_link_libraries(uQueryDB PRIVATE uquerydb_app project_warnings)
