#include "PageInbox.h"

void PageInbox::listen(WebServer& server) {
  server.onOpen([this](uint64_t c) { push(c, {{"t", "open"}}); });
  server.onClose([this](uint64_t c) { push(c, {{"t", "close"}}); });
  server.onMessage([this](uint64_t c, const std::string& text) {
    if (auto m = parsePageMessage(text)) push(c, std::move(*m));
  });
}

void PageInbox::push(uint64_t client, PageMessage m) {
  std::lock_guard<std::mutex> lock(mutex_);
  if (queue_.size() < kMaxQueued) queue_.emplace_back(client, std::move(m));
}

PageInbox::Queue PageInbox::take() {
  std::lock_guard<std::mutex> lock(mutex_);
  Queue out;
  out.swap(queue_);
  return out;
}
