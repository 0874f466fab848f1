# The contact side of the stack (users guide ch. 15, 38-43, 49, 97) without MOOS: contacts
# from node reports, extrapolation, CPA, exclusion filters, the contact manager's alerts and
# summaries (pContactMgrV20, pBasicContactMgr) and the collision detector
# (uFldCollisionDetect). Apps post what the engines return; behaviors build on the contact
# pieces.
add_library(contacts STATIC
  CPAEngine.cpp
  CollisionDetector.cpp
  ColregsSituation.cpp
  ContactAlert.cpp
  ContactFlag.cpp
  ContactManager.cpp
  ContactRecord.cpp
  ContactRelation.cpp
  ContactTracker.cpp
  DecayWindow.cpp
  ExclusionFilter.cpp
  RangeReport.cpp)
target_include_directories(contacts PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(contacts PUBLIC node_report geodesy geometry mission_control ufield moos_util
                      PRIVATE project_warnings)
