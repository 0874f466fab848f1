// moosdb_bench: throughput and latency of a MOOSDB over the wire protocol, so the same run
// compares ours with the original. Prints one key=value line per result. Every count is
// taken at the receivers, which also check that no message is lost or reordered. The
// 1 MiB and ping-pong cases also run through a byte relay (ByteRelay.h) in the same
// invocation and print the DB's figure relative to it, since loads here vary by 2x.
//
//   moosdb_bench                       starts our MOOSDB ($MOOSIVP_BIN) on a free port
//   moosdb_bench --host=H --port=P     measures a running MOOSDB
//   --quick                            smaller runs (CTest smoke test)
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <bit>
#include <cstdio>
#include <cstring>
#include <iostream>
#include <memory>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "BenchClient.h"
#include "ByteRelay.h"
#include "MOOSDBProcess.h"
#include "WireCodec.h"

namespace {

struct Settings {
  std::string host = "127.0.0.1";
  int port = 0;
  double scale = 1.0;  // --quick shrinks every run
  std::string only;    // --only=<case>: run just that case
};

bool g_failed = false;

void result(const std::string& key, double value) {
  std::printf("%s=%.6g\n", key.c_str(), value);
  std::fflush(stdout);
}

void failure(const std::string& what) {
  std::printf("error=%s\n", what.c_str());
  std::fflush(stdout);
  g_failed = true;
}

std::string uniqueName(const std::string& base) {
  static int n = 0;
  return base + "_" + std::to_string(::getpid()) + "_" + std::to_string(n++);
}

// Receives `expected` messages of `key` whose dval runs 0, 1, 2, ... in order; returns the
// monotonic time of the last one, or nothing on loss, reordering or silence.
std::optional<double> receiveSequence(BenchClient& c, const std::string& key, long expected) {
  long next = 0;
  bool bad = false;
  double last = 0;
  c.receive(
      [&](const MsgView& m) {
        if (m.key != key) return true;
        if (static_cast<long>(m.dval) != next) {
          bad = true;
          return false;
        }
        ++next;
        if (next == expected) {
          last = monotonicSeconds();
          return false;
        }
        return true;
      },
      10.0);
  if (bad || next != expected) return std::nullopt;
  return last;
}

// Publication of `total` messages of `key` from pub to sub, `per_packet` per packet, over
// a link already set up (DB subscription or byte relay); returns msgs/s.
double stream(BenchClient& pub, BenchClient& sub, const std::string& key, long total,
              int per_packet, const std::string& payload, char data_type) {
  // One chunk of packets is encoded once; each send patches the values (sequence numbers)
  // in place, so the publisher costs one send() per chunk and no encoding.
  const int packets_per_chunk = per_packet == 1 ? (payload.size() > 4096 ? 1 : 64) : 4;
  std::string chunk;
  std::vector<size_t> value_at;  // offset of each message's dval in the chunk
  const std::string src = pub.name();
  for (int p = 0; p < packets_per_chunk; ++p) {
    moos::wire::PacketWriter w(chunk);
    for (int m = 0; m < per_packet; ++m) {
      // dval follows len, id, two type bytes, four strings (source, two empty, key), time.
      value_at.push_back(chunk.size() + 10 + 16 + src.size() + key.size() + 8);
      CMOOSMsg msg(MOOS_NOTIFY, key, payload, 0.0);
      msg.m_cDataType = data_type;
      msg.m_sSrc = src;
      w.add(msg);
    }
    w.finish();
  }
  const long per_chunk = static_cast<long>(value_at.size());
  total = (total + per_chunk - 1) / per_chunk * per_chunk;
  std::optional<double> end;
  std::thread rx([&] { end = receiveSequence(sub, key, total); });
  const double start = monotonicSeconds();
  double last_timing = start;
  for (long sent = 0; sent < total; sent += per_chunk) {
    for (long i = 0; i < per_chunk; ++i) {
      const double v = static_cast<double>(sent + i);
      std::memcpy(chunk.data() + value_at[i], &v, sizeof v);
    }
    pub.sendAll(chunk);
    const double now = monotonicSeconds();
    if (now - last_timing > 1.0) {
      pub.timing();  // keep-alive; its echo piles up unread, which is harmless
      last_timing = now;
    }
  }
  rx.join();
  if (!end)
    return failure("loss or reordering in 1->1 (" + std::to_string(per_packet) + "/packet)"), 0;
  return static_cast<double>(total) / (*end - start);
}

// 1 -> 1 through the DB; returns msgs/s.
double oneToOne(const Settings& s, long total, int per_packet, const std::string& payload,
                char data_type) {
  BenchClient pub(s.host, s.port), sub(s.host, s.port);
  if (!pub.handshake(uniqueName("bench_pub")) || !sub.handshake(uniqueName("bench_sub")))
    return failure("handshake"), 0;
  const std::string key = uniqueName("BENCH");
  sub.registerVar(key);
  // The DB answers nothing to a REGISTER of an unwritten variable; a TIMING round trip
  // proves it has been processed.
  sub.timing();
  sub.drain(0.2);
  return stream(pub, sub, key, total, per_packet, payload, data_type);
}

// The same bytes through the byte relay (the baseline); returns msgs/s.
double oneToOneRelayed(long total, int per_packet, const std::string& payload, char data_type) {
  ByteRelay relay;
  BenchClient pub("127.0.0.1", relay.port()), sub("127.0.0.1", relay.port());
  pub.setName(uniqueName("bench_pub"));
  return stream(pub, sub, uniqueName("BENCH"), total, per_packet, payload, data_type);
}

// n publishers, each its own variable, and n subscribers to all of them; returns the
// aggregate delivered msgs/s.
double fanIn(const Settings& s, int n, long per_publisher) {
  std::vector<std::unique_ptr<BenchClient>> pubs, subs;
  std::vector<std::string> keys;
  for (int i = 0; i < n; ++i) {
    pubs.push_back(std::make_unique<BenchClient>(s.host, s.port));
    subs.push_back(std::make_unique<BenchClient>(s.host, s.port));
    if (!pubs.back()->handshake(uniqueName("fan_pub")) ||
        !subs.back()->handshake(uniqueName("fan_sub")))
      return failure("handshake"), 0;
    keys.push_back(uniqueName("FAN"));
  }
  for (auto& sub : subs) {
    for (auto& k : keys) sub->registerVar(k);
    sub->timing();
    sub->drain(0.2);
  }
  const std::string payload(64, 'f');
  std::vector<std::string> bufs(n);
  for (int i = 0; i < n; ++i)
    for (long j = 0; j < per_publisher; ++j)
      appendNotifyPacket(bufs[i], pubs[i]->name(), keys[i], static_cast<double>(j), payload, 'S');
  std::atomic<long> delivered{0};
  std::atomic<bool> bad{false};
  std::vector<double> ends(n, 0);
  std::vector<std::thread> rx;
  for (int i = 0; i < n; ++i)
    rx.emplace_back([&, i] {
      std::vector<long> next(n, 0);
      long got = 0;
      const long want = per_publisher * n;
      subs[i]->receive(
          [&](const MsgView& m) {
            for (int k = 0; k < n; ++k) {
              if (m.key != keys[k]) continue;
              if (static_cast<long>(m.dval) != next[k]) bad = true;
              ++next[k];
              break;
            }
            if (++got == want) {
              ends[i] = monotonicSeconds();
              return false;
            }
            return !bad;
          },
          10.0);
      delivered += got;
    });
  const double start = monotonicSeconds();
  std::vector<std::thread> tx;
  for (int i = 0; i < n; ++i)
    tx.emplace_back([&, i] {
      std::string_view all(bufs[i]);
      const size_t chunk = 64 * 1024;
      while (!all.empty()) {
        const size_t len = std::min(chunk, all.size());
        pubs[i]->sendAll(all.substr(0, len));
        all.remove_prefix(len);
      }
    });
  for (auto& t : tx) t.join();
  for (auto& t : rx) t.join();
  if (bad || delivered != per_publisher * n * n) return failure("loss or reordering in fan-in"), 0;
  return static_cast<double>(delivered) / (*std::max_element(ends.begin(), ends.end()) - start);
}

struct Latency {
  double p50_us = 0, p99_us = 0;
};

// Ping-pong over a link already set up (b gets a's `ping`, a gets b's `pong`): one-way
// latency = round trip / 2.
Latency pingPongOver(BenchClient& a, BenchClient& b, const std::string& ping,
                     const std::string& pong, int iterations) {
  const std::string payload(64, 'p');
  std::atomic<bool> ok{true};
  std::thread echo([&] {
    for (int i = 0; i < iterations && ok; ++i) {
      bool got = false;
      b.receive(
          [&](const MsgView& m) {
            if (m.key != ping) return true;
            got = static_cast<int>(m.dval) == i;
            return false;
          },
          5.0);
      if (!got) {
        ok = false;
        return;
      }
      std::string out;
      appendNotifyPacket(out, b.name(), pong, i, payload, 'S');
      b.sendAll(out);
    }
  });
  std::vector<double> samples;
  samples.reserve(iterations);
  for (int i = 0; i < iterations && ok; ++i) {
    std::string out;
    appendNotifyPacket(out, a.name(), ping, i, payload, 'S');
    const double t0 = monotonicSeconds();
    a.sendAll(out);
    bool got = false;
    a.receive(
        [&](const MsgView& m) {
          if (m.key != pong) return true;
          got = static_cast<int>(m.dval) == i;
          return false;
        },
        5.0);
    if (!got) {
      ok = false;
      break;
    }
    samples.push_back((monotonicSeconds() - t0) / 2 * 1e6);
  }
  echo.join();
  if (!ok || samples.empty()) return failure("ping-pong lost a message"), Latency{};
  std::sort(samples.begin(), samples.end());
  return {samples[samples.size() / 2], samples[samples.size() * 99 / 100]};
}

// Ping-pong through the DB.
Latency pingPong(const Settings& s, int iterations) {
  BenchClient a(s.host, s.port), b(s.host, s.port);
  if (!a.handshake(uniqueName("ping")) || !b.handshake(uniqueName("pong")))
    return failure("handshake"), Latency{};
  const std::string ping = uniqueName("PING"), pong = uniqueName("PONG");
  a.registerVar(pong);
  b.registerVar(ping);
  a.timing();
  b.timing();
  a.drain(0.2);
  b.drain(0.2);
  return pingPongOver(a, b, ping, pong, iterations);
}

// The same exchange through the byte relay (the baseline).
Latency pingPongRelayed(int iterations) {
  ByteRelay relay;
  BenchClient a("127.0.0.1", relay.port()), b("127.0.0.1", relay.port());
  a.setName(uniqueName("ping"));
  b.setName(uniqueName("pong"));
  return pingPongOver(a, b, uniqueName("PING"), uniqueName("PONG"), iterations);
}

// Connected clients that do nothing but keep their connection alive.
class IdleClients {
 public:
  IdleClients(const Settings& s, int n) {
    for (int i = 0; i < n; ++i) {
      clients_.push_back(std::make_unique<BenchClient>(s.host, s.port));
      clients_.back()->sendHandshake(uniqueName("idle"));
    }
    for (auto& c : clients_) welcomed_ += c->awaitWelcome(5);
    heartbeat_ = std::thread([this] {
      while (!stop_) {
        for (auto& c : clients_) c->drain(0.0);  // heartbeats when due, echoes discarded
        std::this_thread::sleep_for(std::chrono::milliseconds(100));
      }
    });
  }
  ~IdleClients() {
    stop_ = true;
    heartbeat_.join();
  }
  int welcomed() const { return welcomed_; }

 private:
  std::vector<std::unique_ptr<BenchClient>> clients_;
  std::thread heartbeat_;
  std::atomic<bool> stop_{false};
  int welcomed_ = 0;
};

// 100 clients send their handshakes at once; time until the last WELCOME is read.
double connectBurst(const Settings& s, int n) {
  std::vector<std::unique_ptr<BenchClient>> clients;
  const double start = monotonicSeconds();
  for (int i = 0; i < n; ++i) clients.push_back(std::make_unique<BenchClient>(s.host, s.port));
  for (auto& c : clients) c->sendHandshake(uniqueName("burst"));
  int welcomed = 0;
  for (auto& c : clients) welcomed += c->awaitWelcome(15);
  const double elapsed = monotonicSeconds() - start;
  if (welcomed != n) failure("only " + std::to_string(welcomed) + " of the burst welcomed");
  return elapsed;
}

// Ping-pong while a second subscriber of a 1000 msgs/s, 64 KiB flow stops reading; returns
// the healthy pair's latency and whether the stalled client was cut off.
Latency withStalledReader(const Settings& s, int iterations, bool& cut_off) {
  BenchClient flow_pub(s.host, s.port), stalled(s.host, s.port), watcher(s.host, s.port);
  stalled.setReceiveBuffer(4096);
  if (!flow_pub.handshake(uniqueName("flow")) || !stalled.handshake(uniqueName("stalled")) ||
      !watcher.handshake(uniqueName("watcher")))
    return failure("handshake"), Latency{};
  const std::string flow = uniqueName("FLOW");
  stalled.registerVar(flow);
  watcher.registerVar("DB_EVENT");
  std::atomic<bool> stop{false};
  std::thread publisher([&] {
    const std::string payload(64 << 10, 'x');
    const double t0 = monotonicSeconds();
    for (long i = 0; !stop; ++i) {
      std::string out;
      appendNotifyPacket(out, flow_pub.name(), flow, static_cast<double>(i), payload, 'B');
      flow_pub.sendAll(out);
      const double due = t0 + (i + 1) / 1000.0;
      const double wait = due - monotonicSeconds();
      if (wait > 0) std::this_thread::sleep_for(std::chrono::duration<double>(wait));
      if (i % 1000 == 0) flow_pub.drain(0.0);
    }
  });
  Latency l = pingPong(s, iterations);
  // The flow goes on until the stalled client is cut off (or 10 s pass), however short the
  // latency run was.
  cut_off = false;
  const std::string gone = "disconnected=" + stalled.name();
  watcher.receive(
      [&](const MsgView& m) {
        if (m.key == "DB_EVENT" && m.sval == gone) cut_off = true;
        return !cut_off;
      },
      10.0);
  stop = true;
  publisher.join();
  return l;
}

}  // namespace

int main(int argc, char** argv) {
  static_assert(std::endian::native == std::endian::little, "the bench scans little-endian");
  Settings s;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a.rfind("--host=", 0) == 0)
      s.host = a.substr(7);
    else if (a.rfind("--port=", 0) == 0)
      s.port = std::atoi(a.c_str() + 7);
    else if (a == "--quick")
      s.scale = 0.05;
    else if (a.rfind("--only=", 0) == 0)
      s.only = a.substr(7);
    else if (a == "-h" || a == "--help") {
      std::cout << "usage: moosdb_bench [--host=127.0.0.1] [--port=N] [--quick] [--only=CASE]\n"
                   "Without --port it starts $MOOSIVP_BIN/MOOSDB on a free port.\n"
                   "Cases: connect, one_to_one, batch64, fan_in, binary, pingpong, busy_poll, idle,\n"
                   "stalled (busy_poll only when the benchmark starts our DB itself)\n";
      return 0;
    } else {
      std::cerr << "moosdb_bench: unknown argument " << a << "\n";
      return 2;
    }
  }
  std::unique_ptr<moos::test::MOOSDBProcess> db;
  if (s.port == 0) {
    db = std::make_unique<moos::test::MOOSDBProcess>();
    s.port = db->port();
  }
  auto scaled = [&](long n) { return std::max<long>(1, static_cast<long>(n * s.scale)); };
  const std::string payload64(64, 'm');

  auto run = [&](const char* name) { return s.only.empty() || s.only == name; };
  if (run("connect")) result("connect100_all_welcomed_s", connectBurst(s, 100));
  if (run("one_to_one"))
    result("one_to_one_64B_msgs_per_s", oneToOne(s, scaled(2000000), 1, payload64, 'S'));
  if (run("batch64"))
    result("one_to_one_64B_batch64_msgs_per_s", oneToOne(s, scaled(8000000), 64, payload64, 'S'));
  if (run("fan_in")) result("fan_in_10x10_msgs_per_s", fanIn(s, 10, scaled(100000)));
  if (run("binary")) {
    // DB and relay take turns, twice, and the best of each counts: the machine's load
    // changes from second to second, and a turn each way evens that out.
    const std::string mib(1 << 20, 'b');
    const double mb = static_cast<double>(mib.size()) / 1e6;
    double db_best = 0, relay_best = 0;
    for (int turn = 0; turn < 2; ++turn) {
      db_best = std::max(db_best, oneToOne(s, scaled(1500), 1, mib, 'B') * mb);
      relay_best = std::max(relay_best, oneToOneRelayed(scaled(1500), 1, mib, 'B') * mb);
    }
    result("binary_1MiB_MB_per_s", db_best);
    result("binary_1MiB_relay_MB_per_s", relay_best);
    result("binary_1MiB_db_vs_relay", db_best / relay_best);
  }
  const int iters = static_cast<int>(scaled(20000));
  if (run("pingpong")) {
    // Turns as for the binary case; the round with the lower p50 counts for each.
    auto better = [](const Latency& a, const Latency& b) { return b.p50_us < a.p50_us ? b : a; };
    Latency plain = pingPong(s, iters), relayed = pingPongRelayed(iters);
    plain = better(plain, pingPong(s, iters));
    relayed = better(relayed, pingPongRelayed(iters));
    result("pingpong_64B_p50_us", plain.p50_us);
    result("pingpong_64B_p99_us", plain.p99_us);
    result("pingpong_relay_p50_us", relayed.p50_us);
    result("pingpong_relay_p99_us", relayed.p99_us);
    result("pingpong_p50_db_vs_relay", plain.p50_us / relayed.p50_us);
  }
  if (run("busy_poll") && db) {
    // Our DB's opt-in latency mode (docs/moosdb.md), on a second DB of ours.
    moos::test::MOOSDBProcess busy({"--busy_poll_us=50"});
    Settings b = s;
    b.port = busy.port();
    Latency polled = pingPong(b, iters);
    result("pingpong_busy_poll50_p50_us", polled.p50_us);
    result("pingpong_busy_poll50_p99_us", polled.p99_us);
  }
  if (run("idle")) {
    IdleClients idle(s, 100);
    if (idle.welcomed() != 100) failure("idle clients not all welcomed");
    Latency busy = pingPong(s, iters);
    result("pingpong_100idle_p50_us", busy.p50_us);
    result("pingpong_100idle_p99_us", busy.p99_us);
  }
  if (run("stalled")) {
    bool cut = false;
    Latency stalled = withStalledReader(s, static_cast<int>(scaled(60000)), cut);
    result("stalled_reader_healthy_p50_us", stalled.p50_us);
    result("stalled_reader_healthy_p99_us", stalled.p99_us);
    result("stalled_reader_cut_off", cut ? 1 : 0);
    if (!cut) failure("the stalled reader was not cut off");
  }
  return g_failed ? 1 : 0;
}
