// share_bench: pShare between MOOS communities, one key=value line per result.
//
//   rate    a publisher posts FOO into DB alpha in packets of 50 at a given rate; pShare
//           alpha shares it on localhost:P, pShare bravo listens there, a subscriber on bravo
//           counts (the original's figure: 20k msgs/s 0 lost, 50k 12% lost). Also at full
//           speed, and between two namespaces joined by a veth pair (different "hosts").
//   latency from a post in alpha to its arrival in bravo (the stamp travels with the message,
//           one clock), p50/p99, beside the same path inside one MOOSDB and a raw LCM loop.
//   fleet   a shoreside pShare + MOOSDB receiving 50 simulated vehicle pShares' node reports
//           at 4 Hz (and 50 x 20 variables x 10 Hz): loss, and the CPU of both processes.
//
// As root every case runs in network namespaces of its own (multicast on lo, or a veth
// pair); otherwise over tcpq and a pShareHub. --quick: short runs (CTest smoke test).
#include <lcm/lcm.h>
#include <poll.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <iostream>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include "LcmTransport.h"
#include "MOOSTime.h"
#include "ShareChannel.h"
#include "ShareFrame.h"
#include "ShareTestSupport.h"
#include "TestProcess.h"

using namespace moos::test;
using Clock = std::chrono::steady_clock;

namespace {

double g_scale = 1.0;
bool g_failed = false;

void result(const std::string& line) {
  std::printf("%s\n", line.c_str());
  std::fflush(stdout);
}

std::string fmt(double v, int precision = 1) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", precision, v);
  return buf;
}

double secondsSince(Clock::time_point t) {
  return std::chrono::duration<double>(Clock::now() - t).count();
}

double percentile(std::vector<double> v, double p) {
  if (v.empty()) return -1;
  std::sort(v.begin(), v.end());
  return v[std::min(v.size() - 1, static_cast<size_t>(p * static_cast<double>(v.size())))];
}

// pShare's own counters, from its appcast: frames received, imported, lost, duplicates.
std::string pshareCounters(ShareCommunity& c, const std::string& community) {
  auto q = c.newClient("uAsk");
  q->registerVar("APPCAST");
  q->notify("APPCAST_REQ", "node=" + community + ",app=pShare,duration=3.0,key=bench,thresh=any");
  auto mail = q->collect(
      [](const CMOOSMsg& m) { return m.GetKey() == "APPCAST" && m.GetSource() == "pShare"; }, 5);
  if (mail.empty() || mail.back().GetKey() != "APPCAST") return "no_appcast";
  std::string out;
  const std::string text = mail.back().GetString();
  for (const char* label : {"Frames received:", "Sequence:"}) {
    size_t at = text.find(label);
    if (at == std::string::npos) continue;
    std::string line = text.substr(at, text.find("!@", at) - at);
    std::string squeezed;
    for (char ch : line)
      if (ch != ' ' || (!squeezed.empty() && squeezed.back() != ' ')) squeezed += ch;
    out += (out.empty() ? "" : " | ") + squeezed;
  }
  return out;
}

// Where the communities run: their namespaces (root) or this host with a hub.
struct Setup {
  std::string name;  // udpm, tcpq, veth
  std::unique_ptr<NetNamespace> ns_a, ns_b;
  std::unique_ptr<ShareHubProcess> hub;
  std::string send_host = "localhost";  // host part of alpha's route to bravo
  std::vector<std::string> args;        // extra pShare arguments
};

std::unique_ptr<Setup> makeSetup(const std::string& kind) {
  auto s = std::make_unique<Setup>();
  s->name = kind;
  if (kind == "udpm") {
    s->ns_a = std::make_unique<NetNamespace>("bench");
  } else if (kind == "veth") {
    s->ns_a = std::make_unique<NetNamespace>("benchv", false);
    s->ns_b = std::make_unique<NetNamespace>("benchs", false);
    NetNamespace::link(*s->ns_a, "10.214.0.1", *s->ns_b, "10.214.0.2");
    s->send_host = "10.214.0.2";
  } else {
    s->hub = std::make_unique<ShareHubProcess>();
    s->args = {"--transport=" + s->hub->transport()};
  }
  return s;
}

const NetNamespace* nsB(const Setup& s) { return s.ns_b ? s.ns_b.get() : s.ns_a.get(); }

struct Pair {
  Pair(const Setup& s, int port)
      : bravo("bravo", "  Input = route=localhost:" + std::to_string(port) + "\n", nsB(s), s.args),
        alpha("alpha",
              "  Output = FOO->" + s.send_host + ":" + std::to_string(port) + "\n" +
                  "  Output = PROBE->" + s.send_host + ":" + std::to_string(port) + "\n",
              s.ns_a.get(), s.args) {
    rx = bravo.newClient("uCount");
    rx->registerVar("FOO");
    rx->registerVar("PROBE");
    ok = alpha.waitReady("FOO->", "", 10) && bravo.waitReady("", "localhost:", 10);
    for (int i = 0; ok && i < 100; ++i) {  // until the whole path carries a message
      alpha.client().notify("PROBE", double(i));
      auto got = rx->collect([](const CMOOSMsg& m) { return m.GetKey() == "PROBE"; }, 0.1);
      if (!got.empty() && got.back().GetKey() == "PROBE") return;
    }
    ok = false;
  }
  ShareCommunity bravo;
  ShareCommunity alpha;
  std::unique_ptr<WireTestClient> rx;
  bool ok = false;
};

// Counts FOO at bravo until `expected` arrived or 2 s pass without any.
// A client that only listens still says it is alive (the DB closes clients silent for
// several seconds, as the original does).
void heartbeat(WireTestClient& c, Clock::time_point& last_beat) {
  if (secondsSince(last_beat) < 0.5) return;
  c.timing();
  last_beat = Clock::now();
}

long countFoo(WireTestClient& rx, long expected, Clock::time_point& last) {
  long n = 0;
  Clock::time_point beat = Clock::now();
  while (n < expected) {
    heartbeat(rx, beat);
    auto packet = rx.receivePacket(0.5);
    if (!packet && secondsSince(last) < 2.0) continue;
    if (!packet) break;
    for (const CMOOSMsg& m : *packet)
      if (m.GetKey() == "FOO") {
        ++n;
        last = Clock::now();
      }
  }
  return n;
}

// rate = 0: as fast as the publisher can.
void rateCase(Setup& s, Pair& p, double rate, double seconds) {
  const long packets = std::max(1L, static_cast<long>(rate > 0 ? rate * seconds / 50 : 0));
  const long total_target = rate > 0 ? packets * 50 : static_cast<long>(200000 * g_scale);
  std::atomic<long> received{0};
  Clock::time_point last = Clock::now();
  std::thread counter([&] { received = countFoo(*p.rx, total_target, last); });
  const double cpu_a0 = cpuSeconds(p.alpha.pshare().pid());
  const double cpu_b0 = cpuSeconds(p.bravo.pshare().pid());
  WireTestClient& tx = p.alpha.client();
  const auto start = Clock::now();
  long sent = 0;
  for (long k = 0; sent < total_target; ++k) {
    if (rate > 0)
      std::this_thread::sleep_until(start + std::chrono::duration_cast<Clock::duration>(
                                                std::chrono::duration<double>(k * 50 / rate)));
    std::vector<CMOOSMsg> batch;
    for (int i = 0; i < 50; ++i) batch.push_back(tx.makeNotify("FOO", double(sent++)));
    tx.send(batch);
  }
  const double send_s = secondsSince(start);
  counter.join();
  const double span = std::max(std::chrono::duration<double>(last - start).count(), send_s);
  const long lost = sent - received;
  result("case=rate transport=" + s.name + " offered_per_s=" + (rate > 0 ? fmt(rate, 0) : "max") +
         " sent=" + std::to_string(sent) + " received=" + std::to_string(received.load()) +
         " lost=" + std::to_string(lost) + " lost_pct=" + fmt(100.0 * lost / sent, 2) +
         " delivered_per_s=" + fmt(received / std::max(span, 1e-9), 0) +
         " send_per_s=" + fmt(sent / send_s, 0) +
         " pshare_tx_cpu_pct=" + fmt(100 * (cpuSeconds(p.alpha.pshare().pid()) - cpu_a0) / span) +
         " pshare_rx_cpu_pct=" + fmt(100 * (cpuSeconds(p.bravo.pshare().pid()) - cpu_b0) / span));
  if (lost != 0) result("note=rate_rx_pshare " + pshareCounters(p.bravo, "bravo"));
  if (rate > 0 && rate <= 20000 && lost != 0) g_failed = true;
}

// One-way latencies (us) of `n` posts at `hz` from `tx` to `rx` (the time stamp travels).
std::vector<double> latencies(WireTestClient& tx, WireTestClient& rx, const std::string& key, int n,
                              double hz) {
  std::vector<double> out;
  Clock::time_point beat = Clock::now();
  for (int i = 0; i < n; ++i) {
    heartbeat(rx, beat);
    tx.notify(key, double(i));
    auto got = rx.collect([&](const CMOOSMsg& m) { return m.GetKey() == key; }, 1.0);
    const double now = MOOSTime();
    if (!got.empty() && got.back().GetKey() == key)
      out.push_back((now - got.back().GetTime()) * 1e6);
    std::this_thread::sleep_for(std::chrono::duration<double>(1.0 / hz));
  }
  return out;
}

void latencyCase(Setup& s, Pair& p) {
  const int n = static_cast<int>(2000 * g_scale);
  auto share = latencies(p.alpha.client(), *p.rx, "FOO", n, 200);
  // Baseline: the same post and arrival within one MOOSDB (bravo's), no pShare.
  auto self = p.bravo.newClient("uSelf");
  auto local = latencies(*self, *p.rx, "FOO", n, 200);
  result("case=latency transport=" + s.name + " samples=" + std::to_string(share.size()) +
         " p50_us=" + fmt(percentile(share, 0.5), 0) + " p99_us=" +
         fmt(percentile(share, 0.99), 0) + " one_db_p50_us=" + fmt(percentile(local, 0.5), 0) +
         " one_db_p99_us=" + fmt(percentile(local, 0.99), 0));
}

// Raw LCM: frames of pShare's size, published on one instance and handled on another.
void rawLcmCase(const NetNamespace* ns) {
  NetNamespace::Inside inside(ns);
  const std::string url =
      "udpm://239.255.76.67:" + std::to_string(freeUdpPort()) + "?ttl=0&recv_buf_size=4194304";
  lcm_t* pub = lcm_create(url.c_str());
  lcm_t* sub = lcm_create(url.c_str());
  if (!pub || !sub) {
    result("case=raw_lcm error=no_udpm");
    return;
  }
  struct State {
    long n = 0;
    std::vector<double> lat;
  } st;
  auto handler = [](const lcm_recv_buf_t* rb, const char*, void* u) {
    auto* s = static_cast<State*>(u);
    ++s->n;
    double t = 0;
    std::memcpy(&t, rb->data, sizeof t);
    if (t > 0) s->lat.push_back((MOOSTime() - t) * 1e6);
  };
  lcm_subscription_t* h = lcm_subscribe(sub, "pshare/.*", handler, &st);
  lcm_subscription_set_queue_capacity(h, 100000);
  std::atomic<bool> done{false};
  std::thread rx([&] {
    const int fd = lcm_get_fileno(sub);
    while (!done) {
      pollfd p{fd, POLLIN, 0};
      if (poll(&p, 1, 100) > 0) lcm_handle(sub);
    }
  });
  std::this_thread::sleep_for(std::chrono::milliseconds(200));  // receive socket bound
  std::string frame(110, 'x');                                  // a FOO double frame is ~110 bytes
  const double zero = 0;
  std::memcpy(frame.data(), &zero, sizeof zero);
  const long total = static_cast<long>(200000 * g_scale);
  const auto start = Clock::now();
  for (long i = 0; i < total; ++i)
    lcm_publish(pub, "pshare/127.0.0.1:1", frame.data(), frame.size());
  const double send_s = secondsSince(start);
  for (int i = 0; i < 40 && st.n < total; ++i)
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  const long got = st.n;
  // Latency at 200 Hz.
  const int n = static_cast<int>(2000 * g_scale);
  for (int i = 0; i < n; ++i) {
    const double t = MOOSTime();
    std::memcpy(frame.data(), &t, sizeof t);
    lcm_publish(pub, "pshare/127.0.0.1:1", frame.data(), frame.size());
    std::this_thread::sleep_for(std::chrono::microseconds(5000));
  }
  std::this_thread::sleep_for(std::chrono::milliseconds(100));
  done = true;
  rx.join();
  result("case=raw_lcm transport=udpm sent=" + std::to_string(total) +
         " received=" + std::to_string(got) + " lost_pct=" + fmt(100.0 * (total - got) / total, 2) +
         " send_per_s=" + fmt(total / send_s, 0) + " p50_us=" + fmt(percentile(st.lat, 0.5), 0) +
         " p99_us=" + fmt(percentile(st.lat, 0.99), 0));
  lcm_destroy(pub);
  lcm_destroy(sub);
}

// A shoreside community receiving `vehicles` simulated vehicle pShares, each sending `vars`
// variables at `hz` to the shore's route (frames as pShare makes them, own sender ids).
void fleetCase(Setup& s, int vehicles, int vars, double hz, double seconds) {
  const int port = 9200;
  ShareCommunity shore("shoreside", "  Input = route=localhost:" + std::to_string(port) + "\n",
                       s.ns_a.get(), s.args);
  auto rx = shore.newClient("uCount");
  rx->registerVar("NODE_REPORT");
  for (int v = 1; v < vars; ++v) rx->registerVar("VAR_" + std::to_string(v));
  if (!shore.waitReady("", "localhost:", 10)) {
    result("case=fleet error=shore_not_ready");
    g_failed = true;
    return;
  }
  TransportSettings settings;
  std::string parse_error;
  if (s.hub)
    settings = *TransportSettings::parse(s.hub->transport(), systemResolver(), parse_error);
  const ShareRoute route =
      *parseRoute("localhost:" + std::to_string(port), {}, systemResolver()).route;
  const LcmEndpoint to = sendEndpoint(route, settings);
  std::atomic<long> received{0};
  std::atomic<bool> sending{true};
  std::thread counter([&] {
    Clock::time_point beat = Clock::now();
    while (true) {
      heartbeat(*rx, beat);
      auto packet = rx->receivePacket(0.5);
      if (!packet) {
        if (!sending) break;
        continue;
      }
      for (const CMOOSMsg& m : *packet)
        if (m.GetKey() == "NODE_REPORT" || m.GetKey().rfind("VAR_", 0) == 0) ++received;
    }
  });
  long sent = 0;
  double window = 0, cpu_share = 0, cpu_db = 0;
  {
    NetNamespace::Inside inside(s.ns_a.get());
    LcmTransport transport;
    std::string error;
    std::vector<uint64_t> seq(vehicles, 0);
    const long ticks = static_cast<long>(seconds * hz);
    // Spread the vehicles over the tick so reports do not all arrive at once.
    const double tick_s = 1.0 / hz;
    const double share0 = cpuSeconds(shore.pshare().pid()),
                 db0 = cpuSeconds(shore.db().process().pid());
    const auto start = Clock::now();
    for (long k = 0; k < ticks; ++k) {
      for (int v = 0; v < vehicles; ++v) {
        std::this_thread::sleep_until(
            start + std::chrono::duration_cast<Clock::duration>(
                        std::chrono::duration<double>((k + double(v) / vehicles) * tick_s)));
        const std::string name = "v" + std::to_string(v);
        for (int var = 0; var < vars; ++var) {
          CMOOSMsg m(MOOS_NOTIFY, var == 0 ? "NODE_REPORT" : "VAR_" + std::to_string(var),
                     var == 0 ? "NAME=" + name +
                                    ",X=12.3,Y=-45.6,SPD=1.5,HDG=123.4,DEP=0,LAT=43.8,LON=-70.3,"
                                    "TYPE=kayak,MODE=DRIVE,ALLSTOP=clear,INDEX=" +
                                    std::to_string(k) + ",YAW=12,TIME=1700000000.12,LENGTH=4"
                              : std::string("value_") + std::to_string(k),
                     MOOSTime());
          m.m_sSrc = "pNodeReporter";
          m.m_sOriginatingCommunity = name;
          transport.publish(to, encodeShareFrame(1000 + v, ++seq[v], m), error);
          ++sent;
        }
      }
    }
    window = secondsSince(start);
    cpu_share = cpuSeconds(shore.pshare().pid()) - share0;
    cpu_db = cpuSeconds(shore.db().process().pid()) - db0;
  }
  for (int i = 0; i < 40 && received < sent; ++i)
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  sending = false;
  counter.join();
  const long lost = sent - received;
  result("case=fleet transport=" + s.name + " vehicles=" + std::to_string(vehicles) +
         " vars=" + std::to_string(vars) + " hz=" + fmt(hz, 0) + " seconds=" + fmt(window) +
         " sent=" + std::to_string(sent) + " received=" + std::to_string(received.load()) +
         " lost=" + std::to_string(lost) + " msgs_per_s=" + fmt(sent / window, 0) +
         " pshare_cpu_pct=" + fmt(100 * cpu_share / window) +
         " moosdb_cpu_pct=" + fmt(100 * cpu_db / window));
  if (lost != 0) {
    g_failed = true;
    result("note=fleet_shore_pshare " + pshareCounters(shore, "shoreside"));
  }
}

}  // namespace

int main(int argc, char* argv[]) {
  std::string only, transport_only;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--quick") {
      g_scale = 0.05;
    } else if (a.rfind("--only=", 0) == 0) {
      only = a.substr(7);
    } else if (a.rfind("--transport=", 0) == 0) {
      transport_only = a.substr(12);
    } else {
      std::cout << "usage: share_bench [--quick] [--only=rate|latency|raw|fleet] "
                   "[--transport=udpm|tcpq|veth]\n";
      return a == "--help" ? 0 : 1;
    }
  }
  const bool root = NetNamespace::unavailable().empty();
  result(std::string("machine_cores=") + std::to_string(std::thread::hardware_concurrency()) +
         " namespaces=" + (root ? "yes" : "no (" + NetNamespace::unavailable() + ")"));
  const auto want = [&](const std::string& c) { return only.empty() || only == c; };
  std::vector<std::string> kinds =
      root ? std::vector<std::string>{"udpm", "tcpq", "veth"} : std::vector<std::string>{"tcpq"};
  const double secs = g_scale < 1 ? 0.5 : 5.0;  // per rate case
  for (const std::string& kind : kinds) {
    if (!want("rate") && !want("latency")) break;
    if (!transport_only.empty() && kind != transport_only) continue;
    auto setup = makeSetup(kind);
    NetNamespace* ns = setup->ns_a.get();
    int port = 0;
    {
      NetNamespace::Inside inside(ns);
      port = freeUdpPort();
    }
    Pair pair(*setup, port);
    if (!pair.ok) {
      result("case=rate transport=" + kind + " error=no_path");
      g_failed = true;
      continue;
    }
    if (want("rate")) {
      const std::vector<double> rates =
          g_scale < 1 ? std::vector<double>{20000} : std::vector<double>{20000, 50000, 100000, 0};
      for (double r : rates) rateCase(*setup, pair, r, secs);
    }
    if (want("latency")) latencyCase(*setup, pair);
  }
  if (want("raw") && root) {
    NetNamespace ns("benchraw");
    rawLcmCase(&ns);
  }
  if (want("fleet")) {
    auto setup = makeSetup(root ? "udpm" : "tcpq");
    const double fleet_s = g_scale < 1 ? 1.0 : 10.0;
    fleetCase(*setup, 50, 1, 4, fleet_s);
    if (g_scale >= 1) fleetCase(*setup, 50, 20, 10, fleet_s);
  }
  return g_failed ? 1 : 0;
}
