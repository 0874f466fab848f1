# uHelmScope's logic (users guide ch. 47), free of sockets and terminals: the helm summary
# as it stands after each journal post (shared with alogview), the scope model with its keys,
# and the screens.
add_library(helmscope STATIC HelmSummaryState.cpp HelmScope.cpp HelmScopeReport.cpp)
target_include_directories(helmscope PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(helmscope PUBLIC moos_wire moos_scope moos_util alog PRIVATE project_warnings)
