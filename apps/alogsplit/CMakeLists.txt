add_executable(alogsplit main.cpp)
target_link_libraries(alogsplit PRIVATE alog project_warnings)
