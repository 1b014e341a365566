// peer_registry.cc: the list of peer machines and the switch references' traces they are checked against.
#include "peer_registry.h"

#include <string>
#include <vector>

#include "reference.h"
#include "w2_100_reference.h"
#include "w2_10_reference.h"

namespace bench {

namespace {

std::vector<Peer>& Registry() {
  static std::vector<Peer> peers;  // a function-local static: the peer files register during static init
  return peers;
}

template <class Ring, class Event>
uint64_t RingTrace(int n, Event next) {
  Ring r;
  uint64_t h = FoldText(kFnvBasis, "S" + std::to_string(r.state));
  for (int i = 0; i < RingCheckEvents(n); ++i) {
    r.Dispatch(next);
    h = FoldText(h, "S" + std::to_string(r.state));
  }
  return h;
}

}  // namespace

bool RegisterPeer(const Peer& peer) {
  Registry().push_back(peer);
  return true;
}

const std::vector<Peer>& Peers() { return Registry(); }

uint64_t W1SwitchTrace() {
  ref::W1 r;
  for (int i = 0; i < kW1CheckCycles; ++i) r.Step();
  return r.hash;
}

uint64_t W2SwitchTrace10() { return RingTrace<ref_w2_10::Ring>(10, ref_w2_10::kNext); }
uint64_t W2SwitchTrace100() { return RingTrace<ref_w2_100::Ring>(100, ref_w2_100::kNext); }

uint64_t W3SwitchTrace() {
  ref::W3 r;
  const auto text = [&r] {
    std::string s;
    for (const ref::W3::State st : r.region) {
      if (!s.empty()) s += ',';
      s += static_cast<char>('A' + st);
    }
    return s;
  };
  uint64_t h = FoldText(kFnvBasis, text());
  for (int i = 0; i < kW3CheckTicks; ++i) {
    r.Dispatch(ref::W3::kTick);
    h = FoldText(h, text());
  }
  return h;
}

}  // namespace bench
