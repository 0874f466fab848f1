add_executable(aloggrep main.cpp)
target_link_libraries(aloggrep PRIVATE alog project_warnings)
