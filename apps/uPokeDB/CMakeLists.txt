add_executable(uPokeDB main.cpp PokeDB.cpp)
target_link_libraries(uPokeDB PRIVATE moos_app moos_scope project_warnings)
