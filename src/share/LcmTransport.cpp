#include "LcmTransport.h"

#include <lcm/lcm.h>
#include <poll.h>
#include <sys/eventfd.h>
#include <unistd.h>

#include <atomic>
#include <map>
#include <mutex>
#include <thread>
#include <vector>

namespace {

// Frames queued per subscription between LCM's socket reader and our handler. LCM's default
// (30) drops bursts that a fleet's shoreside sees routinely.
constexpr int kQueueCapacity = 100000;

}  // namespace

struct LcmTransport::Impl {
  struct Instance {
    lcm_t* lcm = nullptr;
    std::mutex publish_mutex;
    bool subscribed = false;
  };

  explicit Impl(LcmTransport& owner) : owner_(owner) {
    wake_fd_ = eventfd(0, EFD_NONBLOCK | EFD_CLOEXEC);
    thread_ = std::thread([this] { run(); });
  }

  ~Impl() {
    stopping_ = true;
    wake();
    if (thread_.joinable()) thread_.join();
    for (auto& [url, inst] : instances_) lcm_destroy(inst->lcm);
    if (wake_fd_ >= 0) close(wake_fd_);
  }

  void wake() const {
    const uint64_t one = 1;
    if (wake_fd_ >= 0 && write(wake_fd_, &one, sizeof one) < 0) {
      // A full eventfd counter still wakes the poll; nothing to do.
    }
  }

  Instance* instance(const std::string& url, std::string& error) {
    std::lock_guard<std::mutex> lock(mutex_);
    auto it = instances_.find(url);
    if (it != instances_.end()) return it->second.get();
    lcm_t* lcm = lcm_create(url.c_str());
    if (!lcm) {
      error = "cannot open LCM " + url +
              (url.rfind("udpm", 0) == 0
                   ? " (udpm needs a multicast route, e.g. ip route add 224.0.0.0/4 dev lo; "
                     "or run with transport=tcpq and a pShareHub, see docs/pshare.md)"
                   : " (is a pShareHub listening there?)");
      return nullptr;
    }
    auto inst = std::make_unique<Instance>();
    inst->lcm = lcm;
    Instance* raw = inst.get();
    instances_.emplace(url, std::move(inst));
    return raw;
  }

  static void onMessage(const lcm_recv_buf_t* rbuf, const char* channel, void* user) {
    auto* self = static_cast<Impl*>(user);
    self->owner_.deliver(channel,
                         std::string_view(static_cast<const char*>(rbuf->data), rbuf->data_size));
  }

  bool subscribe(const LcmEndpoint& what, std::string& error) {
    Instance* inst = instance(what.url, error);
    if (!inst) return false;
    lcm_subscription_t* sub =
        lcm_subscribe(inst->lcm, what.channel.c_str(), &Impl::onMessage, this);
    if (!sub) {
      error = "cannot subscribe to " + what.channel + " on " + what.url;
      return false;
    }
    lcm_subscription_set_queue_capacity(sub, kQueueCapacity);
    {
      std::lock_guard<std::mutex> lock(mutex_);
      inst->subscribed = true;
    }
    wake();  // the receive thread picks up the new descriptor
    return true;
  }

  void run() {
    while (!stopping_) {
      std::vector<pollfd> fds{{wake_fd_, POLLIN, 0}};
      std::vector<lcm_t*> lcms{nullptr};
      {
        std::lock_guard<std::mutex> lock(mutex_);
        for (auto& [url, inst] : instances_)
          if (inst->subscribed) {
            fds.push_back({lcm_get_fileno(inst->lcm), POLLIN, 0});
            lcms.push_back(inst->lcm);
          }
      }
      if (poll(fds.data(), fds.size(), 500) <= 0) continue;
      if (fds[0].revents & POLLIN) {
        uint64_t n;
        if (read(wake_fd_, &n, sizeof n) < 0) {
          // Drained by another wake-up already.
        }
        continue;  // the set of instances may have changed
      }
      for (size_t i = 1; i < fds.size(); ++i)
        if (fds[i].revents & (POLLIN | POLLERR | POLLHUP)) lcm_handle(lcms[i]);
    }
  }

  LcmTransport& owner_;
  std::mutex mutex_;
  std::map<std::string, std::unique_ptr<Instance>> instances_;
  int wake_fd_ = -1;
  std::atomic<bool> stopping_{false};
  std::thread thread_;
};

LcmTransport::LcmTransport() : impl_(std::make_unique<Impl>(*this)) {}

LcmTransport::~LcmTransport() = default;

bool LcmTransport::publish(const LcmEndpoint& to, std::string_view bytes, std::string& error) {
  Impl::Instance* inst = impl_->instance(to.url, error);
  if (!inst) return false;
  std::lock_guard<std::mutex> lock(inst->publish_mutex);
  if (lcm_publish(inst->lcm, to.channel.c_str(), bytes.data(),
                  static_cast<unsigned>(bytes.size())) < 0) {
    error = "LCM publish on " + to.channel + " via " + to.url + " failed";
    return false;
  }
  return true;
}

bool LcmTransport::subscribe(const LcmEndpoint& what, std::string& error) {
  return impl_->subscribe(what, error);
}
