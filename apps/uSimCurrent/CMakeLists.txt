# The app class is a library so unit tests drive it through InProcessComms.
add_library(usimcurrent_app STATIC USimCurrent.cpp)
target_include_directories(usimcurrent_app PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(usimcurrent_app PUBLIC current_field moos_appcast PRIVATE project_warnings)

add_executable(uSimCurrent main.cpp)
target_link_libraries(uSimCurrent PRIVATE usimcurrent_app project_warnings)
