// Macro benchmark of the gossip transport: two transports in one process on loopback (unicast,
// unauthenticated unless --key). Prints figures, asserts nothing. Last lines: updates_per_s, latency_p50_us,
// latency_p99_us, loss.
//   throughput: one sender sets 32-byte keys with double values and calls send() as fast as the receiver
//   keeps
//               up (at most kInFlight records not yet applied), for --seconds; rate = records applied / s.
//   latency:    at a 1 kHz send rate the sender writes one key (value = steady-clock time in us) then calls
//               send(); the receiver's observer records (apply time - value). Loss = 1 - applied / written.
#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "kb/gossip_transport.h"

namespace {

using namespace flotilla::kb;
using Clock = std::chrono::steady_clock;

double now_us() {
  return std::chrono::duration<double, std::micro>(Clock::now().time_since_epoch()).count();
}

struct Pair {
  KnowledgeBase tx_kb{writer_id_for("bench_tx")};
  KnowledgeBase rx_kb{writer_id_for("bench_rx")};
  std::unique_ptr<GossipTransport> tx, rx;
};

bool make_pair(Pair& p, const std::string& key_file, bool observe, std::vector<double>& latencies,
               std::mutex& mu) {
  TransportConfig rc;
  rc.agent_id = "bench_rx";
  rc.bind_host = "127.0.0.1";
  rc.port = 0;
  rc.key_file = key_file;
  rc.resync_s = 3600;
  flotilla::Status s = GossipTransport::create(p.rx_kb, rc, p.rx);
  if (!s.ok()) {
    std::fprintf(stderr, "bench_gossip: %s\n", s.message().c_str());
    return false;
  }
  if (observe) {
    p.rx->set_observer([&](GossipTransport::RecordEvent event, const Record& r) {
      if (event != GossipTransport::RecordEvent::kApplied) return;
      const double lat = now_us() - std::get<double>(r.value);
      std::lock_guard<std::mutex> g(mu);
      latencies.push_back(lat);
    });
  }
  TransportConfig tc = rc;
  tc.agent_id = "bench_tx";
  tc.peers = {{"127.0.0.1", p.rx->bound_port()}};
  s = GossipTransport::create(p.tx_kb, tc, p.tx);
  if (!s.ok()) {
    std::fprintf(stderr, "bench_gossip: %s\n", s.message().c_str());
    return false;
  }
  return p.rx->start().ok() && p.tx->start().ok();
}

}  // namespace

int main(int argc, char** argv) {
  double seconds = 3.0;
  std::string key_file;
  for (int i = 1; i < argc; ++i) {
    if (std::strcmp(argv[i], "--seconds") == 0 && i + 1 < argc)
      seconds = std::atof(argv[++i]);
    else if (std::strcmp(argv[i], "--key") == 0 && i + 1 < argc)
      key_file = argv[++i];
    else {
      std::fprintf(stderr, "usage: bench_gossip [--seconds S] [--key FILE]\n");
      return 2;
    }
  }
  std::mutex mu;
  std::vector<double> latencies;

  // Throughput.
  double updates_per_s = 0;
  {
    Pair p;
    if (!make_pair(p, key_file, false, latencies, mu)) return 1;
    constexpr int kKeys = 4096;
    constexpr uint64_t kInFlight = 16384;
    std::vector<KnowledgeBase::Handle> handles;
    for (int i = 0; i < kKeys; ++i) {
      char key[40];
      std::snprintf(key, sizeof(key), "bench.throughput.key.%011d", i);  // 32 bytes
      handles.push_back(p.tx_kb.handle(key));
    }
    uint64_t written = 0;
    const auto start = Clock::now();
    const uint64_t applied0 = p.rx->counters().records_applied;
    double v = 0;
    while (std::chrono::duration<double>(Clock::now() - start).count() < seconds) {
      const TransportCounters rc = p.rx->counters();
      const uint64_t done = rc.records_applied + rc.records_stale;
      if (written > done + kInFlight) {
        std::this_thread::yield();
        continue;
      }
      for (int i = 0; i < 256; ++i) p.tx_kb.set(handles[static_cast<size_t>(written++ % kKeys)], v += 1.0);
      p.tx->send(0.0);
    }
    const double elapsed = std::chrono::duration<double>(Clock::now() - start).count();
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
    const TransportCounters rc = p.rx->counters();
    updates_per_s = static_cast<double>(rc.records_applied - applied0) / elapsed;
    std::printf("throughput: %.0f records applied in %.2f s, %llu datagrams in, %llu bytes in\n",
                static_cast<double>(rc.records_applied - applied0), elapsed,
                static_cast<unsigned long long>(rc.datagrams_in),
                static_cast<unsigned long long>(rc.bytes_in));
  }

  // Latency and loss at 1 kHz.
  double loss = 0;
  {
    Pair p;
    if (!make_pair(p, key_file, true, latencies, mu)) return 1;
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
    {
      std::lock_guard<std::mutex> g(mu);
      latencies.clear();
    }
    KnowledgeBase::Handle h = p.tx_kb.handle("bench.latency.key.00000000000000");
    const int ticks = static_cast<int>(seconds * 1000);
    auto next = Clock::now();
    for (int i = 0; i < ticks; ++i) {
      next += std::chrono::microseconds(1000);
      std::this_thread::sleep_until(next);
      p.tx_kb.set(h, now_us());
      p.tx->send(static_cast<double>(i) / 1000.0);
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
    std::lock_guard<std::mutex> g(mu);
    loss = 1.0 - static_cast<double>(latencies.size()) / ticks;
    std::printf("latency: %d updates written at 1 kHz, %zu applied\n", ticks, latencies.size());
  }
  std::sort(latencies.begin(), latencies.end());
  auto pct = [&](double q) {
    return latencies.empty()
               ? 0.0
               : latencies[std::min(latencies.size() - 1, static_cast<size_t>(q * latencies.size()))];
  };
  std::printf("mode=unicast auth=%s\n", key_file.empty() ? "off" : "hmac-sha256");
  std::printf("updates_per_s=%.0f\n", updates_per_s);
  std::printf("latency_p50_us=%.1f\n", pct(0.50));
  std::printf("latency_p99_us=%.1f\n", pct(0.99));
  std::printf("loss=%.6f\n", std::max(0.0, loss));
  return 0;
}
