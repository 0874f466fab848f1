add_executable(alogeval main.cpp)
target_link_libraries(alogeval PRIVATE alog project_warnings)
