// bench_nothing.h: the activity of W2's and W3's states, which do nothing (docs/benchmarks.md: no actions).
#pragma once

namespace bench {

template <class Bb>
inline void Nothing(Bb&) {}

}  // namespace bench
