add_executable(alogview main.cpp)
target_link_libraries(alogview PRIVATE alogview_lib project_warnings)
