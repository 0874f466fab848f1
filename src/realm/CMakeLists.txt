# pRealm's logic (users guide ch. 68), free of MOOS connections so it is unit-tested on its
# own: realmcast and watchcast forms, requests, the shadow of the DB, the report, the
# channel summary and its timing, the clients.
add_library(realm STATIC RealmCast.cpp WatchCast.cpp RealmCastRequest.cpp CommunityShadow.cpp
                         RealmReport.cpp ChannelSummary.cpp RealmClients.cpp)
target_include_directories(realm PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(realm PUBLIC moos_wire moos_util PRIVATE mission_control moos_scope
                      moos_appcast project_warnings)
