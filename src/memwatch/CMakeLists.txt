# uMemWatch's logic (inferred from the original's missions and logs; see docs/umemwatch.md):
# which apps to watch, their process ids from <APP>_PID, and when to sample their memory.
# apps/uMemWatch wires it to MOOS and /proc.
add_library(memwatch STATIC MemWatch.cpp)
target_include_directories(memwatch PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(memwatch PUBLIC moos_app moos_util PRIVATE project_warnings)
