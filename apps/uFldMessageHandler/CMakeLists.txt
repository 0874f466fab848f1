# The app class is a library so unit tests drive it through InProcessComms.
add_library(ufldmessagehandler_app STATIC UFldMessageHandler.cpp)
target_include_directories(ufldmessagehandler_app PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(ufldmessagehandler_app PUBLIC ufield_moos moos_appcast
                      PRIVATE project_warnings)

add_executable(uFldMessageHandler main.cpp)
target_link_libraries(uFldMessageHandler PRIVATE ufldmessagehandler_app project_warnings)
