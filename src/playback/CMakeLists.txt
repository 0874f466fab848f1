# uPlayback's logic (docs/uplayback.md): an .alog streamed in time order and filtered, the
# replay's clock, commands and the session; no sockets, unit-tested directly.
add_library(playback STATIC PlaybackReader.cpp PlaybackClock.cpp PlaybackCommand.cpp
                            PlaybackSession.cpp PlaybackCommandLine.cpp)
target_include_directories(playback PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(playback PUBLIC alog moos_util PRIVATE project_warnings)
