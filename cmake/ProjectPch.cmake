# One precompiled header of the standard headers (cmake/pch/ProjectPch.h), made twice and
# reused by every target of the project: by moos_pch for the libraries and behavior plugins,
# position-independent (-fPIC), and by moos_pch_exe for the programs (-fPIE, the compiler's
# default here). A cold build compiles about 900 such files; each saves some 0.6 s of header
# parsing. GCC takes a precompiled header only when it was made with the same code model.
#
# Targets with a precompiled header of their own (the tests') and targets compiled at
# another optimisation level are left alone. Where a header does not match after all, GCC
# quietly parses the real headers instead (slower, never wrong).
foreach(pch moos_pch moos_pch_exe)
  add_library(${pch} STATIC ${CMAKE_CURRENT_LIST_DIR}/pch/ProjectPch.cpp)
  # With the warning flags every target has: -Wpedantic changes the predefined macros
  # (__cpp_runtime_arrays), and a header made without it is refused.
  target_link_libraries(${pch} PRIVATE project_warnings)
  target_precompile_headers(${pch} PRIVATE ${CMAKE_CURRENT_LIST_DIR}/pch/ProjectPch.h)
endforeach()
set_target_properties(moos_pch_exe PROPERTIES POSITION_INDEPENDENT_CODE OFF)

# Libraries compile in batches of this many sources (CMake's unity build): each batch parses
# the precompiled header and instantiates the templates its sources share once, not once
# per source. Sources that cannot share a translation unit say so with
# SKIP_UNITY_BUILD_INCLUSION. -DMOOSIVP_UNITY_BATCH=0 compiles every source on its own.
set(MOOSIVP_UNITY_BATCH 8 CACHE STRING "Sources per unity batch of a library (0: no batches)")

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
    if(t STREQUAL moos_pch OR t STREQUAL moos_pch_exe)
      continue()
    elseif(type MATCHES "^(STATIC|SHARED|MODULE|OBJECT)_LIBRARY$")
      set(pch moos_pch)
    elseif(type STREQUAL EXECUTABLE)
      set(pch moos_pch_exe)
    else()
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
    target_precompile_headers(${t} REUSE_FROM ${pch})
    list(LENGTH sources count)
    if(pch STREQUAL moos_pch AND MOOSIVP_UNITY_BATCH GREATER 0 AND count GREATER 1)
      set_target_properties(${t} PROPERTIES UNITY_BUILD ON
                                            UNITY_BUILD_BATCH_SIZE ${MOOSIVP_UNITY_BATCH})
    endif()
  endforeach()
endfunction()
