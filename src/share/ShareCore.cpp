#include "ShareCore.h"

#include <sstream>

#include "ShareFrame.h"

ShareCore::ShareCore(ShareTransport& transport, ShareCoreOptions options, uint64_t sender_id,
                     Importer importer)
    : transport_(transport),
      options_(std::move(options)),
      sender_(sender_id),
      importer_(std::move(importer)) {
  if (!options_.is_local)
    options_.is_local = [this](const std::string& ip) { return local_.isLocal(ip); };
  transport_.setReceiver(
      [this](const std::string& channel, std::string_view bytes) { receive(channel, bytes); });
}

OutputTable::Effect ShareCore::addOutput(const ShareSpec& spec, double now) {
  std::lock_guard<std::mutex> lock(mutex_);
  return outputs_.add(spec, now);
}

std::string ShareCore::addInput(const InputSpec& spec) {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    std::string error = inputs_.add(spec.route, spec.white_list);
    if (!error.empty()) return error;
  }
  std::string error;
  if (!transport_.subscribe(listenEndpoint(spec.route, options_.transport), error)) return error;
  return "";
}

void ShareCore::share(const CMOOSMsg& msg, double now, std::vector<std::string>& notes) {
  struct Send {
    LcmEndpoint to;
    std::string frame;
  };
  std::vector<Send> sends;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    for (OutputTable::Forward& f : outputs_.route(msg, now, notes)) {
      CMOOSMsg out = msg;
      out.m_sKey = f.name;
      out.m_cMsgType = MOOS_NOTIFY;
      if (out.GetSizeInBytesWhenSerialised() > kMaxShareMessageBytes) {
        notes.push_back("Message size exceeded payload size of 48 kB - not forwarding");
        ++stats_.too_big;
        break;  // as the original: the message's remaining routes are skipped too
      }
      LcmEndpoint to = sendEndpoint(f.route->route, options_.transport);
      const uint64_t seq = ++next_sequence_[to.channel];
      sends.push_back({to, encodeShareFrame(sender_, seq, out)});
      OutputTable::markSent(f, now);
    }
  }
  for (const Send& s : sends) {
    std::string error;
    const bool ok = transport_.publish(s.to, s.frame, error);
    std::lock_guard<std::mutex> lock(mutex_);
    if (ok) {
      ++stats_.sent;
    } else {
      ++stats_.send_errors;
      if (errors_.size() < 16) errors_.push_back(error);
    }
  }
}

void ShareCore::receive(const std::string& channel, std::string_view bytes) {
  std::string ip;
  unsigned port = 0;
  std::string why;
  std::optional<ShareFrame> frame;
  const bool named = parseShareChannel(channel, ip, port);
  if (named) frame = decodeShareFrame(bytes, why);
  const bool local = named && frame && options_.is_local(ip);
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (!named || !frame) {
      ++stats_.bad_frames;
      return;
    }
    const InputRoute* input = inputs_.find(ip, port, local);
    if (!input) {
      ++stats_.not_ours;
      return;
    }
    ++stats_.received;
    const auto verdict = tracker_.accept(frame->sender, channel, frame->sequence);
    stats_.lost = tracker_.lost();
    if (verdict == SequenceTracker::Verdict::Duplicate) {
      ++stats_.duplicates;
      return;
    }
    if (verdict == SequenceTracker::Verdict::Late) ++stats_.late;
    if (!input->admits(frame->msg.GetKey())) {
      ++stats_.white_listed;
      return;
    }
    if (outputs_.sharesExactly(frame->msg.GetKey())) {
      ++stats_.echoes;
      return;
    }
    ++stats_.imported;
  }
  if (importer_) importer_(frame->msg);
}

std::string ShareCore::outputSummary() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return outputs_.summary();
}

std::string ShareCore::inputSummary() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return inputs_.summary();
}

std::string ShareCore::routingTable() const {
  std::lock_guard<std::mutex> lock(mutex_);
  std::ostringstream s;
  s << "--------------------------------------------------\n"
    << "ROUTING INFORMATION (" << options_.transport.text() << ")\n"
    << outputs_.describe() << inputs_.describe()
    << "--------------------------------------------------\n";
  return s.str();
}

ShareStats ShareCore::stats() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return stats_;
}

size_t ShareCore::outputCount() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return outputs_.routeCount();
}

size_t ShareCore::inputCount() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return inputs_.routes().size();
}

std::vector<std::string> ShareCore::takeErrors() {
  std::lock_guard<std::mutex> lock(mutex_);
  std::vector<std::string> out;
  out.swap(errors_);
  return out;
}
