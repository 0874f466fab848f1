#include "InProcessTransport.h"

namespace {

// udpm instances hear everything on their group and port whatever their options (ttl...).
std::string withoutOptions(const std::string& url) { return url.substr(0, url.find('?')); }

}  // namespace

std::shared_ptr<InProcessBus::Member> InProcessBus::join() {
  auto m = std::make_shared<Member>();
  std::lock_guard<std::mutex> lock(mutex_);
  members_.push_back(m);
  return m;
}

void InProcessBus::publish(const LcmEndpoint& to, std::string_view bytes) {
  std::vector<std::shared_ptr<Member>> members;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    ++published_;
    for (auto& w : members_)
      if (auto m = w.lock()) members.push_back(m);
  }
  for (auto& m : members) {
    bool wanted = false;
    {
      std::lock_guard<std::mutex> lock(m->mutex);
      for (const auto& s : m->subs)
        wanted =
            wanted || (s.url == withoutOptions(to.url) && std::regex_match(to.channel, s.channel));
    }
    if (wanted && m->deliver) m->deliver(to.channel, bytes);
  }
}

size_t InProcessBus::published() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return published_;
}

InProcessTransport::InProcessTransport(InProcessBus& bus) : bus_(bus), member_(bus.join()) {
  member_->deliver = [this](const std::string& channel, std::string_view bytes) {
    deliver(channel, bytes);
  };
}

bool InProcessTransport::publish(const LcmEndpoint& to, std::string_view bytes, std::string&) {
  bus_.publish(to, bytes);
  return true;
}

bool InProcessTransport::subscribe(const LcmEndpoint& what, std::string&) {
  std::lock_guard<std::mutex> lock(member_->mutex);
  member_->subs.push_back({withoutOptions(what.url), std::regex(what.channel)});
  return true;
}
