# iSay's logic (users guide ch. 64): utterance requests, their priority queue, the pacing
# between utterances and the speech or audio command for each. apps/iSay runs the commands.
add_library(say STATIC SpeechCommand.cpp UtterPacing.cpp UtterQueue.cpp Utterance.cpp)
target_include_directories(say PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(say PUBLIC moos_util PRIVATE project_warnings)
