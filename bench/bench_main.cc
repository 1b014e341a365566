// bench_main.cc: W1-W3 of docs/benchmarks.md, each generated kse machine (its Behavior: the compiled step)
// beside its switch reference, and the table engine kse::rt::Machine over the same chart as an extra,
// labelled row. Before timing, all run the same inputs and must give the same trace hash; the timed
// loop counts the allocations it makes. After the runs it prints one `ROW|...` line per workload (bench/run
// gathers them into its table).
#include <benchmark/benchmark.h>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <string>
#include <vector>

#include "alloc_counter.h"
#include "kse/runtime/clock.h"
#include "kse/runtime/machine.h"
#include "reference.h"
#include "w1_behavior.h"
#include "w2_1000_behavior.h"
#include "w2_1000_reference.h"
#include "w2_100_behavior.h"
#include "w2_100_reference.h"
#include "w2_10_behavior.h"
#include "w2_10_reference.h"
#include "w3_behavior.h"

namespace {

// FNV-1a over text, so a trace of configuration texts folds into one number.
uint64_t Fold(uint64_t h, const std::string& text) {
  for (const char c : text) h = (h ^ static_cast<unsigned char>(c)) * 1099511628211ULL;
  return (h ^ '|') * 1099511628211ULL;
}

// The last path component of each active leaf in ConfigurationText(): "w3/.../A, w3/.../B" -> "A,B".
std::string Leaves(const std::string& text) {
  std::string out;
  size_t begin = 0;
  while (begin <= text.size()) {
    size_t end = text.find(", ", begin);
    if (end == std::string::npos) end = text.size();
    const std::string path = text.substr(begin, end - begin);
    if (!out.empty()) out += ',';
    out += path.substr(path.rfind('/') + 1);
    begin = end + 2;
  }
  return out;
}

bool trace_mismatch = false;

void CheckSame(const char* what, uint64_t kse_hash, uint64_t ref_hash) {
  if (kse_hash != ref_hash) {
    std::fprintf(stderr, "%s: trace hash of kse %016llx != reference %016llx\n", what,
                 static_cast<unsigned long long>(kse_hash), static_cast<unsigned long long>(ref_hash));
    trace_mismatch = true;
  }
}

// Allocations per iteration of the timed loop, as a benchmark counter.
struct AllocScope {
  benchmark::State& state;
  uint64_t start = bench::AllocationCount();
  ~AllocScope() {
    const double n = static_cast<double>(bench::AllocationCount() - start);
    state.counters["allocs_per_step"] = n / static_cast<double>(state.iterations());
  }
};

// ---- W1 ----

constexpr int kW1CheckCycles = 3 * 4096;

// One percept -> action cycle of the generated machine: step until a move was made.
inline void W1KseCycle(w1::Behavior& b) {
  const uint64_t moves = w1::moves;
  do {
    b.Step();
  } while (w1::moves == moves);
}

inline void W1TableCycle(kse::rt::Machine<w1::Blackboard>& m) {
  const uint64_t moves = w1::moves;
  do {
    m.Step();
  } while (w1::moves == moves);
}

void CheckW1() {
  kse::rt::ManualClock clock;
  w1::Behavior b(&clock);
  b.Start();
  w1::hash = 0;
  for (int i = 0; i < kW1CheckCycles; ++i) W1KseCycle(b);
  ref::W1 r;
  for (int i = 0; i < kW1CheckCycles; ++i) r.Step();
  CheckSame("W1", w1::hash, r.hash);
}

void BM_W1_kse(benchmark::State& state) {
  kse::rt::ManualClock clock;
  w1::Behavior b(&clock);
  b.Start();
  uint64_t steps = 0;
  {
    AllocScope allocs{state};
    for (auto _ : state) {
      const uint64_t moves = w1::moves;
      do {
        b.Step();
        ++steps;
      } while (w1::moves == moves);
    }
  }
  benchmark::DoNotOptimize(w1::hash);
  state.counters["steps_per_cycle"] = static_cast<double>(steps) / static_cast<double>(state.iterations());
}

// The table engine kse::rt::Machine over the same chart (the generated Behavior runs the compiled step).
void CheckW1Table() {
  kse::rt::ManualClock clock;
  w1::Blackboard bb;
  kse::rt::Machine<w1::Blackboard> m(w1::ChartTable(), bb, clock);
  m.Start();
  w1::hash = 0;
  for (int i = 0; i < kW1CheckCycles; ++i) W1TableCycle(m);
  ref::W1 r;
  for (int i = 0; i < kW1CheckCycles; ++i) r.Step();
  CheckSame("W1 (table engine)", w1::hash, r.hash);
}

void BM_W1_table(benchmark::State& state) {
  kse::rt::ManualClock clock;
  w1::Blackboard bb;
  kse::rt::Machine<w1::Blackboard> m(w1::ChartTable(), bb, clock);
  m.Start();
  {
    AllocScope allocs{state};
    for (auto _ : state) W1TableCycle(m);
  }
  benchmark::DoNotOptimize(w1::hash);
}

void BM_W1_switch(benchmark::State& state) {
  ref::W1 r;
  AllocScope allocs{state};
  for (auto _ : state) r.Step();
  benchmark::DoNotOptimize(r.hash);
}

// ---- W2: one macro per ring size, as each model has its own namespace ----

#define KSE_BENCH_W2(N)                                                         \
  void CheckW2_##N() {                                                          \
    kse::rt::ManualClock clock;                                                 \
    w2_##N::Behavior b(&clock);                                                 \
    b.Start();                                                                  \
    b.Step(); /* START -> Loop -> S0, eventless */                              \
    ref_w2_##N::Ring r;                                                         \
    uint64_t kh = Fold(14695981039346656037ULL, Leaves(b.ConfigurationText())); \
    uint64_t rh = Fold(14695981039346656037ULL, "S" + std::to_string(r.state)); \
    for (int i = 0; i < 3 * (N) + 7; ++i) {                                     \
      b.Dispatch(w2_##N::kEvent_next);                                          \
      r.Dispatch(ref_w2_##N::kNext);                                            \
      kh = Fold(kh, Leaves(b.ConfigurationText()));                             \
      rh = Fold(rh, "S" + std::to_string(r.state));                             \
    }                                                                           \
    CheckSame("W2 N=" #N, kh, rh);                                              \
  }                                                                             \
  void BM_W2_kse_##N(benchmark::State& state) {                                 \
    kse::rt::ManualClock clock;                                                 \
    w2_##N::Behavior b(&clock);                                                 \
    b.Start();                                                                  \
    b.Step();                                                                   \
    AllocScope allocs{state};                                                   \
    for (auto _ : state) {                                                      \
      b.Dispatch(w2_##N::kEvent_next);                                          \
    }                                                                           \
  }                                                                             \
  void CheckW2Table_##N() {                                                     \
    kse::rt::ManualClock clock;                                                 \
    w2_##N::Blackboard bb;                                                      \
    kse::rt::Machine<w2_##N::Blackboard> m(w2_##N::ChartTable(), bb, clock);    \
    m.Start();                                                                  \
    m.Step();                                                                   \
    ref_w2_##N::Ring r;                                                         \
    uint64_t kh = Fold(14695981039346656037ULL, Leaves(m.ConfigurationText())); \
    uint64_t rh = Fold(14695981039346656037ULL, "S" + std::to_string(r.state)); \
    for (int i = 0; i < 3 * (N) + 7; ++i) {                                     \
      m.Dispatch(w2_##N::kEvent_next);                                          \
      r.Dispatch(ref_w2_##N::kNext);                                            \
      kh = Fold(kh, Leaves(m.ConfigurationText()));                             \
      rh = Fold(rh, "S" + std::to_string(r.state));                             \
    }                                                                           \
    CheckSame("W2 N=" #N " (table engine)", kh, rh);                            \
  }                                                                             \
  void BM_W2_table_##N(benchmark::State& state) {                               \
    kse::rt::ManualClock clock;                                                 \
    w2_##N::Blackboard bb;                                                      \
    kse::rt::Machine<w2_##N::Blackboard> m(w2_##N::ChartTable(), bb, clock);    \
    m.Start();                                                                  \
    m.Step();                                                                   \
    AllocScope allocs{state};                                                   \
    for (auto _ : state) {                                                      \
      m.Dispatch(w2_##N::kEvent_next);                                          \
    }                                                                           \
  }                                                                             \
  void BM_W2_switch_##N(benchmark::State& state) {                              \
    ref_w2_##N::Ring r;                                                         \
    AllocScope allocs{state};                                                   \
    for (auto _ : state) {                                                      \
      r.Dispatch(ref_w2_##N::kNext);                                            \
      benchmark::DoNotOptimize(r.state);                                        \
    }                                                                           \
  }

KSE_BENCH_W2(10)
KSE_BENCH_W2(100)
KSE_BENCH_W2(1000)

// ---- W3 ----

void CheckW3() {
  kse::rt::ManualClock clock;
  w3::Behavior b(&clock);
  b.Start();
  b.Step();  // every region enters A
  ref::W3 r;
  const auto ref_text = [&r] {
    std::string s;
    for (const ref::W3::State st : r.region) {
      if (!s.empty()) s += ',';
      s += static_cast<char>('A' + st);
    }
    return s;
  };
  uint64_t kh = Fold(14695981039346656037ULL, Leaves(b.ConfigurationText()));
  uint64_t rh = Fold(14695981039346656037ULL, ref_text());
  for (int i = 0; i < 100; ++i) {
    b.Dispatch(w3::kEvent_tick);

    r.Dispatch(ref::W3::kTick);
    kh = Fold(kh, Leaves(b.ConfigurationText()));
    rh = Fold(rh, ref_text());
  }
  CheckSame("W3", kh, rh);
}

void BM_W3_kse(benchmark::State& state) {
  kse::rt::ManualClock clock;
  w3::Behavior b(&clock);
  b.Start();
  b.Step();
  AllocScope allocs{state};
  for (auto _ : state) {
    b.Dispatch(w3::kEvent_tick);
  }
}

void CheckW3Table() {
  kse::rt::ManualClock clock;
  w3::Blackboard bb;
  kse::rt::Machine<w3::Blackboard> m(w3::ChartTable(), bb, clock);
  m.Start();
  m.Step();
  w3::Behavior b(&clock);
  b.Start();
  b.Step();
  uint64_t th = Fold(14695981039346656037ULL, Leaves(m.ConfigurationText()));
  uint64_t ch = Fold(14695981039346656037ULL, Leaves(b.ConfigurationText()));
  for (int i = 0; i < 100; ++i) {
    m.Dispatch(w3::kEvent_tick);
    b.Dispatch(w3::kEvent_tick);

    th = Fold(th, Leaves(m.ConfigurationText()));
    ch = Fold(ch, Leaves(b.ConfigurationText()));
  }
  CheckSame("W3 (table engine against the compiled step)", th, ch);
}

void BM_W3_table(benchmark::State& state) {
  kse::rt::ManualClock clock;
  w3::Blackboard bb;
  kse::rt::Machine<w3::Blackboard> m(w3::ChartTable(), bb, clock);
  m.Start();
  m.Step();
  AllocScope allocs{state};
  for (auto _ : state) {
    m.Dispatch(w3::kEvent_tick);
  }
}

void BM_W3_switch(benchmark::State& state) {
  ref::W3 r;
  AllocScope allocs{state};
  for (auto _ : state) {
    r.Dispatch(ref::W3::kTick);
    benchmark::DoNotOptimize(r.region);
  }
}

// Keeps the median CPU time and the allocation counter of each benchmark for the ROW lines.
class RowReporter : public benchmark::ConsoleReporter {
 public:
  struct Figure {
    double ns = 0;
    double allocs = 0;
  };
  std::map<std::string, Figure> figures;

  void ReportRuns(const std::vector<Run>& runs) override {
    for (const Run& run : runs) {
      // The median of the repetitions, or the single run when there are none.
      if (run.run_type == Run::RT_Aggregate && run.aggregate_name != "median") continue;
      const std::string name = run.run_name.function_name;
      Figure& f = figures[name];
      f.ns = run.GetAdjustedCPUTime();
      const auto it = run.counters.find("allocs_per_step");
      if (it != run.counters.end()) f.allocs = it->second.value;
    }
    ConsoleReporter::ReportRuns(runs);
  }

  void PrintRow(const char* workload, const char* kse, const char* ref, double target) {
    const Figure k = figures[kse];
    const Figure r = figures[ref];
    const double ratio = r.ns > 0 ? k.ns / r.ns : 0;
    std::printf("ROW|%s|%.2f ns|%.2f ns|%.1fx|<= %.1fx|%s|allocs/step %.0f (switch %.0f)\n", workload, k.ns, r.ns,
                ratio, target, ratio <= target && k.allocs == 0 ? "met" : "MISSED", k.allocs, r.allocs);
  }
  /// The table engine's row: the same workload on kse::rt::Machine, no target (the reference engine).
  void PrintTableRow(const char* workload, const char* table, const char* ref) {
    const Figure k = figures[table];
    const Figure r = figures[ref];
    const double ratio = r.ns > 0 ? k.ns / r.ns : 0;
    std::printf("ROW|%s, table engine|%.2f ns|%.2f ns|%.1fx|-|-|allocs/step %.0f (reference engine kse::rt::Machine)\n",
                workload, k.ns, r.ns, ratio, k.allocs);
  }
};

}  // namespace

BENCHMARK(BM_W1_kse);
BENCHMARK(BM_W1_table);
BENCHMARK(BM_W1_switch);
BENCHMARK(BM_W2_kse_10);
BENCHMARK(BM_W2_table_10);
BENCHMARK(BM_W2_switch_10);
BENCHMARK(BM_W2_kse_100);
BENCHMARK(BM_W2_table_100);
BENCHMARK(BM_W2_switch_100);
BENCHMARK(BM_W2_kse_1000);
BENCHMARK(BM_W2_table_1000);
BENCHMARK(BM_W2_switch_1000);
BENCHMARK(BM_W3_kse);
BENCHMARK(BM_W3_table);
BENCHMARK(BM_W3_switch);

// Either engine of a ring or of W3: as the timed loops, the first step takes START -> Loop -> S0,
// so each event then finds the queue empty (without it one deferred event would stay queued ahead
// of every Dispatch).
template <class Machine, class Event>
void DispatchLoop(Machine& m, Event event, long count) {
  m.Start();
  m.Step();
  for (long i = 0; i < count; ++i) m.Dispatch(event);
}

// The hand-written switch of a ring.
template <class Ring, class Event>
void RingLoop(Event event, long count) {
  Ring r;
  for (long i = 0; i < count; ++i) {
    r.Dispatch(event);
    benchmark::DoNotOptimize(r.state);
  }
}

// `kse_bench --loop NAME COUNT`: only COUNT iterations of one machine's step, no timing, for
// valgrind --tool=callgrind (instructions per step = total / COUNT, stable under load).
int Loop(const std::string& name, long count) {
  kse::rt::ManualClock clock;
  if (name == "W1") {
    w1::Behavior b(&clock);
    b.Start();
    for (long i = 0; i < count; ++i) W1KseCycle(b);
  } else if (name == "W2_10") {
    w2_10::Behavior b(&clock);
    DispatchLoop(b, w2_10::kEvent_next, count);
  } else if (name == "W2_1000") {
    w2_1000::Behavior b(&clock);
    DispatchLoop(b, w2_1000::kEvent_next, count);
  } else if (name == "W3") {
    w3::Behavior b(&clock);
    DispatchLoop(b, w3::kEvent_tick, count);
  } else if (name == "W1_table") {
    w1::Blackboard bb;
    kse::rt::Machine<w1::Blackboard> m(w1::ChartTable(), bb, clock);
    m.Start();
    for (long i = 0; i < count; ++i) W1TableCycle(m);
  } else if (name == "W2_10_table") {
    w2_10::Blackboard bb;
    kse::rt::Machine<w2_10::Blackboard> m(w2_10::ChartTable(), bb, clock);
    DispatchLoop(m, w2_10::kEvent_next, count);
  } else if (name == "W2_1000_table") {
    w2_1000::Blackboard bb;
    kse::rt::Machine<w2_1000::Blackboard> m(w2_1000::ChartTable(), bb, clock);
    DispatchLoop(m, w2_1000::kEvent_next, count);
  } else if (name == "W3_table") {
    w3::Blackboard bb;
    kse::rt::Machine<w3::Blackboard> m(w3::ChartTable(), bb, clock);
    DispatchLoop(m, w3::kEvent_tick, count);
  } else if (name == "W1_switch") {
    ref::W1 r;
    for (long i = 0; i < count; ++i) r.Step();
    benchmark::DoNotOptimize(r.hash);
  } else if (name == "W2_10_switch") {
    RingLoop<ref_w2_10::Ring>(ref_w2_10::kNext, count);
  } else if (name == "W2_1000_switch") {
    RingLoop<ref_w2_1000::Ring>(ref_w2_1000::kNext, count);
  } else if (name == "W3_switch") {
    ref::W3 r;
    for (long i = 0; i < count; ++i) {
      r.Dispatch(ref::W3::kTick);
      benchmark::DoNotOptimize(r.region);
    }
  } else {
    std::fprintf(stderr,
                 "kse_bench --loop: unknown machine %s (W1, W2_10, W2_1000, W3, or one of them + _table or _switch)\n",
                 name.c_str());
    return 2;
  }
  return 0;
}

int main(int argc, char** argv) {
  if (argc == 4 && std::string(argv[1]) == "--loop") return Loop(argv[2], std::atol(argv[3]));
  CheckW1();
  CheckW2_10();
  CheckW2_100();
  CheckW2_1000();
  CheckW3();
  CheckW1Table();
  CheckW2Table_10();
  CheckW2Table_100();
  CheckW2Table_1000();
  CheckW3Table();
  if (trace_mismatch) return 1;
  std::printf("trace hashes: kse (compiled step and table engine) == switch for W1, W2 (10, 100, 1000), W3\n");
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 2;
  RowReporter reporter;
  benchmark::RunSpecifiedBenchmarks(&reporter);
  benchmark::Shutdown();
  reporter.PrintRow("W1 step", "BM_W1_kse", "BM_W1_switch", 2.0);
  reporter.PrintRow("W2 ring N=10", "BM_W2_kse_10", "BM_W2_switch_10", 1.5);
  reporter.PrintRow("W2 ring N=100", "BM_W2_kse_100", "BM_W2_switch_100", 1.5);
  reporter.PrintRow("W2 ring N=1000", "BM_W2_kse_1000", "BM_W2_switch_1000", 1.5);
  reporter.PrintRow("W3 4 regions x 3", "BM_W3_kse", "BM_W3_switch", 2.0);
  reporter.PrintTableRow("W1 step", "BM_W1_table", "BM_W1_switch");
  reporter.PrintTableRow("W2 ring N=10", "BM_W2_table_10", "BM_W2_switch_10");
  reporter.PrintTableRow("W2 ring N=100", "BM_W2_table_100", "BM_W2_switch_100");
  reporter.PrintTableRow("W2 ring N=1000", "BM_W2_table_1000", "BM_W2_switch_1000");
  reporter.PrintTableRow("W3 4 regions x 3", "BM_W3_table", "BM_W3_switch");
  return 0;
}
