add_executable(alogclip main.cpp)
target_link_libraries(alogclip PRIVATE alog project_warnings)
