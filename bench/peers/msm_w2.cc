// msm_w2.cc: W2 (docs/benchmarks.md), the flat ring S0 ... S(N-1) of one event `Next`, in Boost.MSM for N = 10 and 100.
//
// The transition table has one row per state, written out by the preprocessor (BOOST_PP_ENUM). MPL
// ships sequences of at most 50 elements; the 100-row table needs mpl::vector51 ... vector100, which
// this file generates from MPL's own numbered.hpp (possible only with the preprocessed headers off).
// N = 1000 is not built: BOOST_PP_ENUM and BOOST_PP_ITERATE stop at 256, so its table would need
// another construction, and this file alone already takes ~35 CPU s and ~2.6 GB at N = 100.
// The include order and the iteration's header path belong to the preprocessor, not to style:
// clang-format off
#define BOOST_MPL_CFG_NO_PREPROCESSED_HEADERS
#define BOOST_MPL_LIMIT_VECTOR_SIZE 50
#include <boost/mpl/vector/vector50.hpp>
#include <boost/preprocessor/iterate.hpp>
namespace boost::mpl {
#define BOOST_PP_ITERATION_PARAMS_1 (3, (51, 100, <boost/mpl/vector/aux_/numbered.hpp>))
#include BOOST_PP_ITERATE()
}  // namespace boost::mpl

#include <boost/msm/back/state_machine.hpp>
#include <boost/msm/front/functor_row.hpp>
#include <boost/msm/front/state_machine_def.hpp>
#include <boost/mpl/vector.hpp>
#include <boost/preprocessor/repetition/enum.hpp>
// clang-format on

#include <array>
#include <string>
#include <utility>

#include "peer_bench.h"

namespace {

namespace msm = boost::msm;
namespace msmf = boost::msm::front;
namespace mpl = boost::mpl;

struct Next {};

/// State I of a ring (of whichever size: each ring's table names its own states).
template <int N, int I>
struct S : msmf::state<> {};

#define KSE_MSM_RING_ROW(z, i, n) msmf::Row<S<n, i>, Next, S<n, (i + 1) % n>>

template <int N>
struct RingDef;
template <>
struct RingDef<10> : msmf::state_machine_def<RingDef<10>> {
  using initial_state = S<10, 0>;
  struct transition_table : mpl::vector10<BOOST_PP_ENUM(10, KSE_MSM_RING_ROW, 10)> {};
};
template <>
struct RingDef<100> : msmf::state_machine_def<RingDef<100>> {
  using initial_state = S<100, 0>;
  struct transition_table : mpl::vector100<BOOST_PP_ENUM(100, KSE_MSM_RING_ROW, 100)> {};
};

#undef KSE_MSM_RING_ROW

template <int N>
using Ring = msm::back::state_machine<RingDef<N>>;

// The index I of the active S<N, I>, from the state ids MSM gives the table's states.
template <int N, size_t... I>
int ActiveIndex(const Ring<N>& ring, std::index_sequence<I...>) {
  static const std::array<int, N> ids = {
      msm::back::get_state_id<typename Ring<N>::stt, S<N, static_cast<int>(I)>>::value...};
  for (int i = 0; i < N; ++i) {
    if (ids[static_cast<size_t>(i)] == ring.current_state()[0]) return i;
  }
  return -1;
}

template <int N>
uint64_t Trace() {
  Ring<N> ring;
  ring.start();
  const auto text = [&ring] { return "S" + std::to_string(ActiveIndex<N>(ring, std::make_index_sequence<N>())); };
  uint64_t h = bench::FoldText(bench::kFnvBasis, text());
  for (int i = 0; i < bench::RingCheckEvents(N); ++i) {
    ring.process_event(Next());
    h = bench::FoldText(h, text());
  }
  return h;
}

template <int N>
void BM_W2(benchmark::State& state) {
  Ring<N> ring;
  ring.start();
  bench::PeerAllocScope allocs{state};
  for (auto _ : state) {
    ring.process_event(Next());
    benchmark::DoNotOptimize(ring.current_state()[0]);
  }
}

void BM_W2_msm_10(benchmark::State& state) { BM_W2<10>(state); }
void BM_W2_msm_100(benchmark::State& state) { BM_W2<100>(state); }
BENCHMARK(BM_W2_msm_10);
BENCHMARK(BM_W2_msm_100);

const bool registered = bench::RegisterPeer({"W2 ring N=10", "Boost.MSM", "BM_W2_msm_10", "BM_W2_switch_10", &Trace<10>,
                                             &bench::W2SwitchTrace10}) &&
                        bench::RegisterPeer({"W2 ring N=100", "Boost.MSM", "BM_W2_msm_100", "BM_W2_switch_100",
                                             &Trace<100>, &bench::W2SwitchTrace100});

}  // namespace
