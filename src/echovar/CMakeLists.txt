# pEchoVar's logic (users guide ch. 57): echo and flip mappings, the echo cycle check, the
# conditions and the mail held while they are unmet. apps/pEchoVar wires it to MOOS.
add_library(echovar STATIC EchoCycle.cpp EchoVar.cpp FlipMapping.cpp HeldMail.cpp)
target_include_directories(echovar PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(echovar PUBLIC logic moos_util PRIVATE project_warnings)
