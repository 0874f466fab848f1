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
  share(MOOSMSG_LIST{msg}, now, notes);
}

void ShareCore::share(const MOOSMSG_LIST& mail, double now, std::vector<std::string>& notes) {
  struct Frame {
    LcmEndpoint to;
    std::string bytes;
    size_t limit = 0;
    size_t count = 0;
  };
  std::vector<Frame> frames;
  std::map<std::string, size_t> open;  // url + channel -> the frame still being filled
  {
    std::lock_guard<std::mutex> lock(mutex_);
    for (const CMOOSMsg& msg : mail) {
      for (OutputTable::Forward& f : outputs_.route(msg, now, notes)) {
        CMOOSMsg out = msg;
        out.m_sKey = f.name;
        out.m_cMsgType = MOOS_NOTIFY;
        const size_t size = out.GetSizeInBytesWhenSerialised();
        if (size > kMaxShareMessageBytes) {
          notes.push_back("Message size exceeded payload size of 48 kB - not forwarding");
          ++stats_.too_big;
          break;  // as the original: the message's remaining routes are skipped too
        }
        LcmEndpoint to = sendEndpoint(f.route->route, options_.transport);
        const std::string key = to.url + " " + to.channel;
        auto it = open.find(key);
        if (it == open.end() || frames[it->second].bytes.size() + size > frames[it->second].limit) {
          Frame fr;
          fr.limit = f.route->route.isLoopback() ||
                             options_.transport.kind == TransportSettings::Kind::Tcpq
                         ? kLocalFrameBytes
                         : kNetworkFrameBytes;
          startShareFrame(fr.bytes, sender_, ++next_sequence_[to.channel]);
          fr.to = std::move(to);
          frames.push_back(std::move(fr));
          open[key] = frames.size() - 1;
          it = open.find(key);
        }
        appendShareMessage(frames[it->second].bytes, out);
        ++frames[it->second].count;
        OutputTable::markSent(f, now);
      }
    }
  }
  for (const Frame& fr : frames) {
    std::string error;
    const bool ok = transport_.publish(fr.to, fr.bytes, error);
    std::lock_guard<std::mutex> lock(mutex_);
    if (ok) {
      ++stats_.frames_sent;
      stats_.sent += fr.count;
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
  std::vector<CMOOSMsg*> imports;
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
    ++stats_.frames_received;
    const auto verdict = tracker_.accept(frame->sender, channel, frame->sequence);
    stats_.lost = tracker_.lost();
    if (verdict == SequenceTracker::Verdict::Duplicate) {
      ++stats_.duplicates;
      return;
    }
    if (verdict == SequenceTracker::Verdict::Late) ++stats_.late;
    for (CMOOSMsg& m : frame->msgs) {
      ++stats_.received;
      if (!input->admits(m.GetKey())) {
        ++stats_.white_listed;
      } else if (outputs_.sharesExactly(m.GetKey())) {
        ++stats_.echoes;
      } else {
        ++stats_.imported;
        imports.push_back(&m);
      }
    }
  }
  if (importer_)
    for (CMOOSMsg* m : imports) importer_(*m);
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
