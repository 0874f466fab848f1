# The terminal side of the console viewers (uXMS, uMAC, uHelmScope, uTermCommand): raw keys
# from a terminal or a pipe, report screens (replace on a terminal, follow one another in a
# pipe, paced), session names.
add_library(console STATIC ConsoleInput.cpp ReportScreen.cpp SessionName.cpp)
target_include_directories(console PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(console PRIVATE moos_app project_warnings)
