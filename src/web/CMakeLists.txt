# The viewers' web side (docs/scene-and-rendering.md): a Boost.Beast HTTP + WebSocket server
# (Beast only inside WebServer.cpp), the page assets compiled in, the pages' messages, and the
# realmcast pane (RealmPane: pRealm's mail in, the page's message out).
set(assets ${CMAKE_CURRENT_SOURCE_DIR}/assets/index.html ${CMAKE_CURRENT_SOURCE_DIR}/assets/viewer.js
           ${CMAKE_CURRENT_SOURCE_DIR}/assets/viewer.css ${CMAKE_CURRENT_SOURCE_DIR}/assets/alogview.js
           ${CMAKE_CURRENT_SOURCE_DIR}/assets/alogview.css)
set(generated ${CMAKE_CURRENT_BINARY_DIR}/PageAssets.cpp)
add_custom_command(OUTPUT ${generated}
                   COMMAND ${CMAKE_COMMAND} -DOUT=${generated} "-DASSETS=${assets}" -P
                           ${CMAKE_CURRENT_SOURCE_DIR}/EmbedAssets.cmake
                   DEPENDS ${assets} ${CMAKE_CURRENT_SOURCE_DIR}/EmbedAssets.cmake
                   COMMENT "Embedding the page assets" VERBATIM)
add_library(web STATIC WebServer.cpp PageInbox.cpp PageMessage.cpp PageView.cpp ViewerPage.cpp RealmPane.cpp
                ${generated})
target_include_directories(web PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(web PUBLIC scene appcast_view Threads::Threads PRIVATE Boost::headers Boost::json project_warnings)
