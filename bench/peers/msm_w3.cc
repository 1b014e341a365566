// msm_w3.cc: W3 (docs/benchmarks.md), four orthogonal regions of A -> B -> C -> A on `tick`, in Boost.MSM.
//
// MSM's regions are the initial states listed in `initial_state`; process_event offers the event to
// every region, so one `Tick` moves all four.
#include <boost/mpl/vector.hpp>
#include <boost/msm/back/state_machine.hpp>
#include <boost/msm/front/functor_row.hpp>
#include <boost/msm/front/state_machine_def.hpp>

#include <string>

#include "peer_bench.h"

namespace {

namespace msm = boost::msm;
namespace msmf = boost::msm::front;
namespace mpl = boost::mpl;

struct Tick {};

// Each region has its own three states (MSM tells regions apart by their states' types).
template <int R>
struct A : msmf::state<> {};
template <int R>
struct B : msmf::state<> {};
template <int R>
struct C : msmf::state<> {};

struct RegionsDef : msmf::state_machine_def<RegionsDef> {
  using initial_state = mpl::vector<A<0>, A<1>, A<2>, A<3>>;
  struct transition_table
      : mpl::vector<
            //        source event target
            msmf::Row<A<0>, Tick, B<0>>, msmf::Row<B<0>, Tick, C<0>>, msmf::Row<C<0>, Tick, A<0>>,  //
            msmf::Row<A<1>, Tick, B<1>>, msmf::Row<B<1>, Tick, C<1>>, msmf::Row<C<1>, Tick, A<1>>,  //
            msmf::Row<A<2>, Tick, B<2>>, msmf::Row<B<2>, Tick, C<2>>, msmf::Row<C<2>, Tick, A<2>>,  //
            msmf::Row<A<3>, Tick, B<3>>, msmf::Row<B<3>, Tick, C<3>>, msmf::Row<C<3>, Tick, A<3>>> {};
};
using Regions = msm::back::state_machine<RegionsDef>;

// "A,B,C,A": the active state of each region, by the ids MSM gives the table's states.
std::string Text(const Regions& m) {
  using msm::back::get_state_id;
  using Stt = Regions::stt;
  static const int ids[4][3] = {
      {get_state_id<Stt, A<0>>::value, get_state_id<Stt, B<0>>::value, get_state_id<Stt, C<0>>::value},
      {get_state_id<Stt, A<1>>::value, get_state_id<Stt, B<1>>::value, get_state_id<Stt, C<1>>::value},
      {get_state_id<Stt, A<2>>::value, get_state_id<Stt, B<2>>::value, get_state_id<Stt, C<2>>::value},
      {get_state_id<Stt, A<3>>::value, get_state_id<Stt, B<3>>::value, get_state_id<Stt, C<3>>::value}};
  std::string s;
  for (int r = 0; r < 4; ++r) {
    if (!s.empty()) s += ',';
    char name = '?';
    for (int k = 0; k < 3; ++k) {
      if (ids[r][k] == m.current_state()[r]) name = static_cast<char>('A' + k);
    }
    s += name;
  }
  return s;
}

uint64_t Trace() {
  Regions m;
  m.start();
  uint64_t h = bench::FoldText(bench::kFnvBasis, Text(m));
  for (int i = 0; i < bench::kW3CheckTicks; ++i) {
    m.process_event(Tick());
    h = bench::FoldText(h, Text(m));
  }
  return h;
}

void BM_W3_msm(benchmark::State& state) {
  Regions m;
  m.start();
  bench::PeerAllocScope allocs{state};
  for (auto _ : state) {
    m.process_event(Tick());
    benchmark::DoNotOptimize(m.current_state()[0]);
  }
}
BENCHMARK(BM_W3_msm);

const bool registered =
    bench::RegisterPeer({"W3 4 regions x 3", "Boost.MSM", "BM_W3_msm", "BM_W3_switch", &Trace, &bench::W3SwitchTrace});

}  // namespace
