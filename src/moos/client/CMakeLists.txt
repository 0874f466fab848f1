# The comms layer: the transport interface, the Asio TCP client (Asio stays in its .cpp) and
# the in-process fake that app unit tests use.
add_library(moos_client STATIC MOOSComms.cpp SubscriptionSet.cpp SkewEstimator.cpp
                               InProcessComms.cpp MOOSAsyncCommClient.cpp)
target_include_directories(moos_client PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(moos_client PUBLIC moos_wire moos_util PRIVATE Boost::headers Threads::Threads
                                                                project_warnings)
