add_executable(alogsort main.cpp)
target_link_libraries(alogsort PRIVATE alog project_warnings)
