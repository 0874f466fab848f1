// The messages a viewer's pages send, queued on the server thread and taken on the app
// thread, which owns the state they change. open/close arrive as {"t":"open"} and
// {"t":"close"} among the page's own messages, so one handler sees a page's whole life.
#pragma once

#include <cstdint>
#include <deque>
#include <mutex>
#include <utility>

#include "PageMessage.h"
#include "WebServer.h"

class PageInbox {
 public:
  // Messages queued and not yet taken beyond this mean a page is flooding: its messages are
  // dropped.
  static constexpr size_t kMaxQueued = 1000;
  using Queue = std::deque<std::pair<uint64_t, PageMessage>>;

  // Queues what `server`'s pages send (call before server.start()); the inbox must outlive
  // the running server.
  void listen(WebServer& server);
  void push(uint64_t client, PageMessage m);
  // Everything queued, oldest first, leaving the inbox empty.
  Queue take();

 private:
  std::mutex mutex_;
  Queue queue_;
};
