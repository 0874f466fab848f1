#The app class is a library : pBasicContactMgr runs it too, and unit tests drive it
#through InProcessComms.
add_library(pcontactmgr_app STATIC PContactMgr.cpp)
    target_include_directories(pcontactmgr_app PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
        target_link_libraries(
            pcontactmgr_app PUBLIC contacts ufield_moos moos_appcast PRIVATE project_warnings)

            add_executable(pContactMgrV20 main.cpp)
                target_link_libraries(pContactMgrV20 PRIVATE pcontactmgr_app project_warnings)
