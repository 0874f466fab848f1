# The app class is a library so unit tests drive it through InProcessComms.
add_library(ufldnodebroker_app STATIC UFldNodeBroker.cpp)
target_include_directories(ufldnodebroker_app PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(ufldnodebroker_app PUBLIC ufield_moos moos_appcast PRIVATE project_warnings)

add_executable(uFldNodeBroker main.cpp)
target_link_libraries(uFldNodeBroker PRIVATE ufldnodebroker_app project_warnings)
