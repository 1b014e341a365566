// alloc_counter.h: how many times the global operator new ran (alloc_counter.cc replaces it).
#pragma once

#include <cstdint>

namespace bench {

/// Allocations by any form of the global operator new since the program started.
uint64_t AllocationCount();

}  // namespace bench
