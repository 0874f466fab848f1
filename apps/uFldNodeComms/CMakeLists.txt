# The app class is a library so unit tests drive it through InProcessComms.
add_library(ufldnodecomms_app STATIC UFldNodeComms.cpp)
target_include_directories(ufldnodecomms_app PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(ufldnodecomms_app PUBLIC ufield_moos moos_appcast PRIVATE project_warnings)

add_executable(uFldNodeComms main.cpp)
target_link_libraries(uFldNodeComms PRIVATE ufldnodecomms_app project_warnings)
