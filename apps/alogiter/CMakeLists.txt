add_executable(alogiter main.cpp)
target_link_libraries(alogiter PRIVATE alog project_warnings)
