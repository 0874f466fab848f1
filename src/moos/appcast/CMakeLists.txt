# AppCasting on top of CMOOSApp: the AppCast report, APPCAST_REQ bookkeeping, the app class.
add_library(moos_appcast STATIC AppCast.cpp AppCastRequest.cpp AppCastingMOOSApp.cpp
                             ReportTable.cpp)
target_include_directories(moos_appcast PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(moos_appcast PUBLIC moos_app moos_util PRIVATE project_warnings)
