# The app class is a library so unit tests drive it through InProcessComms.
add_library(usimmarine_app STATIC USimMarine.cpp)
target_include_directories(usimmarine_app PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(usimmarine_app PUBLIC marine_sim geodesy moos_appcast PRIVATE project_warnings)

# Launch scripts call both names (ARCHITECTURE.md, compatibility promise 4).
foreach(name uSimMarineV22 uSimMarine)
  add_executable(${name} main.cpp)
  target_compile_definitions(${name} PRIVATE SIM_APP_NAME="${name}")
  target_link_libraries(${name} PRIVATE usimmarine_app project_warnings)
endforeach()
