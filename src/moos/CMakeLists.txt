# Message type and wire codec: no Asio here, so anything may link it cheaply.
add_library(moos_wire STATIC MOOSMsg.cpp WireCodec.cpp LockStepProtocol.cpp)
target_include_directories(moos_wire PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(moos_wire PUBLIC moos_util PRIVATE project_warnings)

add_subdirectory(db)       # MOOSDB core and its Asio server
add_subdirectory(client)   # asynchronous comms client
add_subdirectory(app)      # CMOOSApp framework
add_subdirectory(appcast)  # AppCasting layer on top of CMOOSApp
