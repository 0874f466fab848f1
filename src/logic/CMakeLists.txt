# The logic-condition language (users guide ch. 22): parsing and evaluation against any
# source of variable values, and the lead/pass/fail sequences pMissionEval and alogeval grade.
add_library(logic STATIC
  LogicCondition.cpp
  LogicNode.cpp
  LogicParser.cpp
  LogicSequence.cpp
  LogicValue.cpp
  LogicVariables.cpp
  ModeMatch.cpp
  Relation.cpp)
target_include_directories(logic PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(logic PUBLIC moos_util PRIVATE project_warnings)
