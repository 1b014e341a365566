// peer_registry.h: how each peer file (Boost.MSM, Boost.Statechart) hands its W1-W3 machines to kse_bench_peers.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace bench {

/// One peer machine of one workload: its trace, the switch's trace by the same scheme, and its benchmark.
struct Peer {
  const char* workload;            ///< as kse_bench's rows: "W1 step", "W2 ring N=10", "W3 4 regions x 3"
  const char* library;             ///< "Boost.MSM (flattened)", "Boost.Statechart", ...
  const char* benchmark;           ///< its Google Benchmark function name
  const char* reference;           ///< the switch benchmark it is measured against (peers_main.cc)
  uint64_t (*trace)();             ///< the peer's trace hash over the check's inputs
  uint64_t (*reference_trace)();   ///< the switch reference's trace hash over the same inputs
};

/// Adds a peer (from a namespace-scope initialiser of its file); returns true.
bool RegisterPeer(const Peer& peer);
/// Every registered peer, in registration order.
const std::vector<Peer>& Peers();

/// FNV-1a over text, the scheme of kse_bench's W2/W3 checks: a trace of configuration texts -> one number.
inline uint64_t FoldText(uint64_t h, const std::string& text) {
  for (const char c : text) h = (h ^ static_cast<unsigned char>(c)) * 1099511628211ULL;
  return (h ^ '|') * 1099511628211ULL;
}
inline constexpr uint64_t kFnvBasis = 14695981039346656037ULL;

/// W1 is checked over 3 x 4096 cycles (every percept byte three times), as in kse_bench.
inline constexpr int kW1CheckCycles = 3 * 4096;
/// W2 rings: 3N + 7 events (three laps and a bit); W3: 100 ticks.
inline constexpr int RingCheckEvents(int n) { return 3 * n + 7; }
inline constexpr int kW3CheckTicks = 100;

/// The switch references' traces (peer_registry.cc).
uint64_t W1SwitchTrace();
uint64_t W2SwitchTrace10();
uint64_t W2SwitchTrace100();
uint64_t W3SwitchTrace();

}  // namespace bench
