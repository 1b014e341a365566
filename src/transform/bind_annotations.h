// The bind-annotations pass: `.kse.yaml` keys -> the statechart's transitions and activities.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "model/annotations.h"
#include "model/diagnostics.h"
#include "model/statechart.h"

namespace kse {

/// A copy of `chart` carrying the annotations: each transition key resolved (full state paths or
/// any unique suffix of them, `#N` telling apart transitions of one pair) and its expression stored
/// in expr/expr_text/expr_origin; variables, events, activity bindings and the framework copied.
/// Ambiguous keys, unknown states, keys bound twice and activities naming no basic state are
/// errors; a key whose states exist but that matches no transition is a warning (stale).
/// Returns nullopt only if `chart` is empty.
std::optional<Statechart> BindAnnotations(const Statechart& chart, const Annotations& annotations,
                                          DiagnosticSink& sink);

/// True when the state path `path` is `ref` or ends with "/" + `ref`.
bool PathMatches(const std::string& path, const std::string& ref);

/// The transitions (indexes into chart.transitions, in model order) that a key may mean.
/// `index` is the key's `#N` (0 = none): it keeps only the N-th transition of its pair.
std::vector<size_t> MatchTransitionKey(const Statechart& chart, const std::string& source_ref,
                                       const std::string& target_ref, int index);

/// How many transitions join the same (source, target) pair as transition `i`.
int PairCount(const Statechart& chart, size_t i);

/// For every transition in model order, the shortest key naming it alone: `choice -> turnLeft`,
/// `Move/choice -> turnLeft`, with ` #N` (N = 1-based rank in its pair) when several transitions
/// join the same pair.
std::vector<std::string> TransitionKeys(const Statechart& chart);

/// The keys of one chart, indexed once: Key(i) == TransitionKeys(chart)[i], and Match() ==
/// MatchTransitionKey(chart, ...), for callers that ask many times (the behavior warnings, `kse
/// fmt` and `kse scaffold --update` over every key of a file). Keeps a reference to `chart`.
class TransitionKeyIndex {
 public:
  explicit TransitionKeyIndex(const Statechart& chart);
  ~TransitionKeyIndex();
  std::string Key(size_t i) const;
  std::vector<size_t> Match(const std::string& source_ref, const std::string& target_ref, int index) const;

 private:
  struct Index;
  std::unique_ptr<const Index> index_;
};

/// The activity a basic state runs: its name without a `#N` repeat suffix (`a#2` -> `a`).
std::string ActivityName(const State& state);

}  // namespace kse
