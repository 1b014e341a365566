// peers_main.cc: kse_bench_peers, the Boost.MSM and Boost.Statechart machines of W1-W3 (the other files of
// bench/peers/) beside the same switch references as kse_bench. Before timing, each peer's trace hash
// must equal the switch's; after the runs it prints one `ROW|...` line per peer (bench/run merges them
// into its table, after kse's rows).
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cstdio>
#include <map>
#include <string>
#include <vector>

#include "peer_bench.h"
#include "peer_registry.h"
#include "reference.h"
#include "w2_100_reference.h"
#include "w2_10_reference.h"

namespace {

// ---- the switch references, as kse_bench times them ----

void BM_W1_switch(benchmark::State& state) {
  ref::W1 r;
  bench::PeerAllocScope allocs{state};
  for (auto _ : state) r.Step();
  benchmark::DoNotOptimize(r.hash);
}

template <class Ring, class Event>
void RingSwitch(benchmark::State& state, Event next) {
  Ring r;
  bench::PeerAllocScope allocs{state};
  for (auto _ : state) {
    r.Dispatch(next);
    benchmark::DoNotOptimize(r.state);
  }
}
void BM_W2_switch_10(benchmark::State& state) { RingSwitch<ref_w2_10::Ring>(state, ref_w2_10::kNext); }
void BM_W2_switch_100(benchmark::State& state) { RingSwitch<ref_w2_100::Ring>(state, ref_w2_100::kNext); }

void BM_W3_switch(benchmark::State& state) {
  ref::W3 r;
  bench::PeerAllocScope allocs{state};
  for (auto _ : state) {
    r.Dispatch(ref::W3::kTick);
    benchmark::DoNotOptimize(r.region);
  }
}

BENCHMARK(BM_W1_switch);
BENCHMARK(BM_W2_switch_10);
BENCHMARK(BM_W2_switch_100);
BENCHMARK(BM_W3_switch);

// Keeps the median CPU time and the allocation counter of each benchmark (as kse_bench's reporter).
class RowReporter : public benchmark::ConsoleReporter {
 public:
  struct Figure {
    double ns = 0;
    double allocs = 0;
  };
  std::map<std::string, Figure> figures;

  void ReportRuns(const std::vector<Run>& runs) override {
    for (const Run& run : runs) {
      if (run.run_type == Run::RT_Aggregate && run.aggregate_name != "median") continue;
      Figure& f = figures[run.run_name.function_name];
      f.ns = run.GetAdjustedCPUTime();
      const auto it = run.counters.find("allocs_per_step");
      if (it != run.counters.end()) f.allocs = it->second.value;
    }
    ConsoleReporter::ReportRuns(runs);
  }

  void PrintRow(const bench::Peer& peer) {
    if (figures.count(peer.benchmark) == 0) return;  // filtered out by --benchmark_filter
    const Figure p = figures[peer.benchmark];
    const Figure r = figures[peer.reference];
    const double ratio = r.ns > 0 ? p.ns / r.ns : 0;
    std::printf("ROW|%s, %s|%.2f ns|%.2f ns (switch, same binary)|%.1fx|-|-|allocs/step %.2f (switch %.0f)\n",
                peer.workload, peer.library, p.ns, r.ns, ratio, p.allocs, r.allocs);
  }
};

}  // namespace

int main(int argc, char** argv) {
  std::vector<bench::Peer> peers = bench::Peers();
  // Static initialisation order across files is unspecified: rows go by workload, then library.
  std::sort(peers.begin(), peers.end(), [](const bench::Peer& a, const bench::Peer& b) {
    const int w = std::string(a.workload).compare(b.workload);
    return w != 0 ? w < 0 : std::string(a.library) < b.library;
  });
  bool mismatch = false;
  for (const bench::Peer& peer : peers) {
    const uint64_t got = peer.trace();
    const uint64_t want = peer.reference_trace();
    if (got != want) {
      std::fprintf(stderr, "%s, %s: trace hash %016llx != switch reference %016llx\n", peer.workload,
                   peer.library, static_cast<unsigned long long>(got), static_cast<unsigned long long>(want));
      mismatch = true;
    }
  }
  if (mismatch) return 1;
  std::printf("trace hashes: peers == switch for");
  for (const bench::Peer& peer : peers) std::printf(" [%s, %s]", peer.workload, peer.library);
  std::printf("\n");
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 2;
  RowReporter reporter;
  benchmark::RunSpecifiedBenchmarks(&reporter);
  benchmark::Shutdown();
  for (const bench::Peer& peer : peers) reporter.PrintRow(peer);
  return 0;
}
