# What uMAC knows and shows, free of sockets and terminals so it is unit-tested on its own:
# the tree of appcasts by node and app, key IDs, keys, the request policy, the screens; and
# the realmcast side a viewer keeps (the tree of realmcasts and watchcasts, its requests,
# the watch cluster tables).
add_library(appcast_view STATIC AppCastTree.cpp ViewerIds.cpp MACKeys.cpp ViewerRequests.cpp
                                MACReport.cpp RealmCastTree.cpp RealmRequests.cpp
                                WatchClusterReport.cpp)
target_include_directories(appcast_view PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(appcast_view PUBLIC moos_appcast moos_scope moos_util realm
                      PRIVATE project_warnings)
