// peer_bench.h: what each peer benchmark file uses: the registry and the timed loop's allocation count.
#pragma once

#include <benchmark/benchmark.h>

#include <cstdint>

#include "alloc_counter.h"
#include "peer_registry.h"

namespace bench {

/// Allocations per iteration of the timed loop, as kse_bench's "allocs_per_step" counter.
struct PeerAllocScope {
  benchmark::State& state;
  uint64_t start = AllocationCount();
  ~PeerAllocScope() {
    const double n = static_cast<double>(AllocationCount() - start);
    state.counters["allocs_per_step"] = n / static_cast<double>(state.iterations());
  }
};

}  // namespace bench
