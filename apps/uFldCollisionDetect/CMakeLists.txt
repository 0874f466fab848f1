# The app class is a library so unit tests drive it through InProcessComms.
add_library(ufldcollisiondetect_app STATIC UFldCollisionDetect.cpp)
target_include_directories(ufldcollisiondetect_app PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(ufldcollisiondetect_app PUBLIC contacts logic ufield_moos moos_appcast
                      PRIVATE project_warnings)

add_executable(uFldCollisionDetect main.cpp)
target_link_libraries(uFldCollisionDetect PRIVATE ufldcollisiondetect_app project_warnings)
