# Each behavior is a plugin, libBHV_<Name>.so, loaded by the helm exactly as third-party
# behaviors are. They land in one folder that the helm searches by default. Every BHV_*
# folder with a CMakeLists.txt is built; a new behavior needs no edit of this file.
add_library(behavior_common STATIC common/ConstantValueBehavior.cpp
            common/CourseSpeedCoupling.cpp common/CruiseSpeed.cpp common/OwnshipPosition.cpp
            common/ViewPointMarker.cpp common/HeadingSpeedFunction.cpp common/FlagLists.cpp
            common/AOF_ContactCPA.cpp common/CPARefinery.cpp common/IvPContactBehavior.cpp)
target_include_directories(behavior_common PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/common)
target_link_libraries(behavior_common PUBLIC helm ivpbuild contacts PRIVATE project_warnings)

# `behaviors` builds them all (the helm and the tests that load plugins depend on it).
add_custom_target(behaviors)

# moos_behavior(<BHV_Name> <sources...>)
function(moos_behavior name)
  add_library(${name} MODULE ${ARGN})
  target_link_libraries(${name} PRIVATE behavior_common helm ivpbuild project_warnings)
  set_target_properties(${name} PROPERTIES
    LIBRARY_OUTPUT_DIRECTORY ${MOOSIVP_BEHAVIOR_OUTPUT_DIR})
  add_dependencies(behaviors ${name})
endfunction()

file(GLOB behavior_lists CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/BHV_*/CMakeLists.txt)
foreach(list ${behavior_lists})
  get_filename_component(dir ${list} DIRECTORY)
  add_subdirectory(${dir})
endforeach()
