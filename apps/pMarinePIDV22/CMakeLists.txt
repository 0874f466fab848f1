# The app class is a library so unit tests drive it through InProcessComms.
add_library(pmarinepid_app STATIC PMarinePID.cpp)
target_include_directories(pmarinepid_app PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(pmarinepid_app PUBLIC marine_pid moos_appcast PRIVATE project_warnings)

# Launch scripts call both names (ARCHITECTURE.md, compatibility promise 4).
foreach(name pMarinePIDV22 pMarinePID)
  add_executable(${name} main.cpp)
  target_compile_definitions(${name} PRIVATE PID_APP_NAME="${name}")
  target_link_libraries(${name} PRIVATE pmarinepid_app project_warnings)
endforeach()
