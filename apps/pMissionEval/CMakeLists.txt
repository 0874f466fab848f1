# The app class is a library so unit tests drive it through InProcessComms.
add_library(pmissioneval_app STATIC PMissionEval.cpp)
target_include_directories(pmissioneval_app PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(pmissioneval_app PUBLIC mission_control moos_appcast PRIVATE project_warnings)

add_executable(pMissionEval main.cpp)
target_link_libraries(pMissionEval PRIVATE pmissioneval_app project_warnings)
