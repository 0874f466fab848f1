add_executable(alogrm main.cpp)
target_link_libraries(alogrm PRIVATE alog project_warnings)
