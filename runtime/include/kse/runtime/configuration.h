// ConfigurationStore: the per-state storage both engines step over (active states, active children, rule-13 stamps).
#pragma once

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <initializer_list>
#include <vector>

#include "kse/runtime/chart.h"

namespace kse::rt {

/// What a running machine knows about each state of its chart: the active configuration (a flag per
/// state, the active child of each OR) and the two stamps of rule 13 (the step that last entered a
/// state, the step that ran an activity in a region). Sized once, at construction; never reallocated.
///
/// Both engines derive from it (through ChartEngine<Bb>): the table engine Machine<Bb> and the
/// compiled step's CompiledMachine<Bb>. A base rather than a member so that either step, the
/// generated one included (`active_[3] = 1;`), indexes the arrays directly: no accessor call, no
/// indirection, the same code as when each engine had its own copy. The cold paths that walk the
/// chart's tree over these arrays (the test hook's configuration, the active leaves) live here once.
class ConfigurationStore {
 protected:
  ConfigurationStore() = default;

  static std::size_t Index(StateId s) { return static_cast<std::size_t>(s); }

  /// Room for `state_count` states: nothing active, no stamps.
  void SizeConfiguration(int state_count) {
    const std::size_t n = Index(static_cast<StateId>(state_count));
    active_child_.assign(n, kNoState);
    active_.assign(n, 0);
    ran_activity_.assign(n, 0u);
    entered_.assign(n, 0u);
  }
  /// Forgets every stamp (when the step stamp wraps around).
  void ClearStamps() {
    std::fill(ran_activity_.begin(), ran_activity_.end(), 0u);
    std::fill(entered_.begin(), entered_.end(), 0u);
  }
  /// Makes `leaves` and their ancestors the active configuration, silently: an OR without a listed
  /// descendant rests at its START, as does every unlisted AND region. False if a leaf is out of
  /// range (what was set so far stays) or two leaves are siblings in one OR (nothing stays active).
  template <class Bb>
  bool SetActiveLeaves(const State<Bb>* states, int state_count, std::initializer_list<StateId> leaves);
  /// Writes the active leaf states under `state`, in model order, to out[n..capacity); returns the new n.
  template <class Bb>
  int CollectLeaves(const State<Bb>* states, StateId state, StateId* out, int n, int capacity) const;
  /// What the storage allocated.
  std::size_t ConfigurationHeapBytes() const {
    return active_child_.capacity() * sizeof(StateId) + active_.capacity() +
           (ran_activity_.capacity() + entered_.capacity()) * sizeof(std::uint32_t);
  }

  std::vector<StateId> active_child_;        // per OR state: its active child or kNoState
  std::vector<std::uint8_t> active_;         // per state: 1 while active
  std::vector<std::uint32_t> ran_activity_;  // per OR state: stamp of the step that ran an activity in it
  std::vector<std::uint32_t> entered_;       // per state: stamp of the step that last entered it

 private:
  void ClearConfiguration() {
    std::fill(active_.begin(), active_.end(), std::uint8_t{0});
    std::fill(active_child_.begin(), active_child_.end(), kNoState);
  }
  /// Below an active `state`: each OR without an active child at its START, every AND region active.
  template <class Bb>
  void CompleteSilently(const State<Bb>* states, StateId state);
};

template <class Bb>
bool ConfigurationStore::SetActiveLeaves(const State<Bb>* states, int state_count,
                                         std::initializer_list<StateId> leaves) {
  ClearConfiguration();
  for (const StateId leaf : leaves) {
    if (leaf < 0 || leaf >= state_count) return false;
    for (StateId x = leaf; x != kNoState; x = states[x].parent) {
      active_[Index(x)] = 1;
      const StateId p = states[x].parent;
      if (p == kNoState || states[p].kind != Kind::kOr) continue;
      StateId& child = active_child_[Index(p)];
      if (child != kNoState && child != x) {
        ClearConfiguration();
        return false;
      }
      child = x;
    }
  }
  active_[0] = 1;
  CompleteSilently(states, 0);
  return true;
}

template <class Bb>
void ConfigurationStore::CompleteSilently(const State<Bb>* states, StateId state) {
  const State<Bb>& s = states[state];
  if (s.kind == Kind::kOr) {
    StateId c = active_child_[Index(state)];
    if (c == kNoState) {
      for (c = s.first_child; states[c].kind != Kind::kStart; c = states[c].next_sibling) {
      }
      active_child_[Index(state)] = c;
      active_[Index(c)] = 1;
    }
    CompleteSilently(states, c);
  } else if (s.kind == Kind::kAnd) {
    for (StateId r = s.first_child; r != kNoState; r = states[r].next_sibling) {
      active_[Index(r)] = 1;
      CompleteSilently(states, r);
    }
  }
}

template <class Bb>
int ConfigurationStore::CollectLeaves(const State<Bb>* states, StateId state, StateId* out, int n,
                                      int capacity) const {
  bool has_active_child = false;
  for (StateId c = states[state].first_child; c != kNoState; c = states[c].next_sibling) {
    if (active_[Index(c)] != 0) {
      has_active_child = true;
      n = CollectLeaves(states, c, out, n, capacity);
    }
  }
  if (!has_active_child && n < capacity) out[n++] = state;
  return n;
}

}  // namespace kse::rt
