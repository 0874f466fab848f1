# The uField pieces that link a fleet (users guide ch. 55, 93-96): host records and pShare
# route strings, bridges, the node and shore broker handshakes, node messages, the comms
# range rules and the uFldNodeComms / uFldMessageHandler engines, and host IP detection.
# Free of MOOS (apps post what the engines return), so each is unit-tested directly.
add_library(ufield STATIC
  BridgeSpec.cpp
  CommsRange.cpp
  HostIPDetector.cpp
  HostInfoPublisher.cpp
  HostRecord.cpp
  MessageHandler.cpp
  NodeBroker.cpp
  NodeComms.cpp
  NodeMessage.cpp
  PShareOutputSummary.cpp
  PShareRoutes.cpp
  ShoreBroker.cpp)
target_include_directories(ufield PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(ufield PUBLIC node_report geodesy geometry mission_control moos_util
                      PRIVATE project_warnings)

# Hands the engines' Postings to a MOOS app's Notify().
add_library(ufield_moos STATIC PostingSink.cpp)
target_include_directories(ufield_moos PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(ufield_moos PUBLIC ufield moos_app PRIVATE project_warnings)
