add_executable(alogscan main.cpp)
target_link_libraries(alogscan PRIVATE alog project_warnings)
