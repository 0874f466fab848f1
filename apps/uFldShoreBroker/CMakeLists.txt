# The app class is a library so unit tests drive it through InProcessComms.
add_library(ufldshorebroker_app STATIC UFldShoreBroker.cpp)
target_include_directories(ufldshorebroker_app PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(ufldshorebroker_app PUBLIC ufield_moos moos_appcast PRIVATE project_warnings)

add_executable(uFldShoreBroker main.cpp)
target_link_libraries(uFldShoreBroker PRIVATE ufldshorebroker_app project_warnings)
