# One precompiled header of the standard headers (cmake/pch/ProjectPch.h), made once by
# moos_pch and reused by every library and behavior plugin of the project. A cold build
# compiles about 800 such files; each saved some 0.6 s of header parsing.
#
# Only libraries take part: they are all position-independent (-fPIC) and compiled with the
# same flags as moos_pch, which a precompiled header needs. Executables (-fPIE), targets
# with a precompiled header of their own (the tests') and targets compiled at another
# optimisation level are left alone. Where a header does not match after all, GCC quietly
# parses the real headers instead (slower, never wrong).
add_library(moos_pch STATIC ${CMAKE_CURRENT_LIST_DIR}/pch/ProjectPch.cpp)
# With the warning flags every target has: -Wpedantic changes the predefined macros
# (__cpp_runtime_arrays), and a header made without it is refused.
target_link_libraries(moos_pch PRIVATE project_warnings)
target_precompile_headers(moos_pch PRIVATE ${CMAKE_CURRENT_LIST_DIR}/pch/ProjectPch.h)

function(_moos_targets_below dir out)
  get_property(targets DIRECTORY ${dir} PROPERTY BUILDSYSTEM_TARGETS)
  get_property(subdirs DIRECTORY ${dir} PROPERTY SUBDIRECTORIES)
  foreach(sub IN LISTS subdirs)
    _moos_targets_below(${sub} more)
    list(APPEND targets ${more})
  endforeach()
  set(${out} ${targets} PARENT_SCOPE)
endfunction()

# Called once every target is defined (the end of the top CMakeLists.txt).
function(moos_reuse_project_pch)
  _moos_targets_below(${CMAKE_SOURCE_DIR} targets)
  foreach(t IN LISTS targets)
    get_target_property(type ${t} TYPE)
    if(NOT type MATCHES "^(STATIC|SHARED|MODULE|OBJECT)_LIBRARY$" OR t STREQUAL moos_pch)
      continue()
    endif()
    get_target_property(own ${t} PRECOMPILE_HEADERS)
    get_target_property(reused ${t} PRECOMPILE_HEADERS_REUSE_FROM)
    get_target_property(options ${t} COMPILE_OPTIONS)
    get_target_property(sources ${t} SOURCES)
    list(FILTER sources INCLUDE REGEX "\\.(cpp|cc|cxx)$")
    if(own OR reused OR "-O0" IN_LIST options OR NOT sources)
      continue()
    endif()
    target_precompile_headers(${t} REUSE_FROM moos_pch)
  endforeach()
endfunction()
