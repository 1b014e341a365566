// BindAnnotations: resolves `.kse.yaml` transition keys and activity names against the statechart.
#include "transform/bind_annotations.h"

#include <algorithm>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <string_view>
#include <tuple>
#include <utility>

#include "model/suggest.h"

namespace kse {
namespace {

std::string LastComponent(const std::string& ref) {
  const size_t slash = ref.rfind('/');
  return slash == std::string::npos ? ref : ref.substr(slash + 1);
}

/// The last `n` '/'-separated pieces of `path` (all of it when it has exactly `n`), or nullopt
/// when it has fewer. PathMatches(path, ref) holds exactly when LastPieces(path, pieces of ref) == ref.
std::optional<std::string_view> LastPieces(const std::string& path, size_t n) {
  size_t end = path.size();
  size_t cut = std::string::npos;
  for (size_t k = 0; k < n; ++k) {
    if (end == std::string::npos) return std::nullopt;
    cut = end == 0 ? std::string::npos : path.rfind('/', end - 1);
    end = cut;
  }
  return std::string_view(path).substr(cut == std::string::npos ? 0 : cut + 1);
}

size_t Pieces(std::string_view ref) { return static_cast<size_t>(std::count(ref.begin(), ref.end(), '/')) + 1; }

/// State paths computed once, and transitions indexed by their source's and target's names, so that
/// matching a key looks only at the transitions whose ends could match. Within one pair of names,
/// the transitions are sorted once per pair of suffix lengths (a "level") by their suffixes, so a
/// key is matched by binary search: `|C~|10000` (10 000 copies of the same transitions, each key
/// tried against every copy before) takes linear time, not quadratic.
class KeyIndex {
 public:
  explicit KeyIndex(const Statechart& chart) : chart_(chart) {
    paths_.reserve(chart.states.size());
    for (size_t s = 0; s < chart.states.size(); ++s) paths_.push_back(chart.Path(static_cast<StateId>(s)));
    for (size_t i = 0; i < chart.transitions.size(); ++i) {
      const Transition& t = chart.transitions[i];
      by_names_[{chart.state(t.source).name, chart.state(t.target).name}].push_back(i);
      pair_counts_[{t.source, t.target}]++;
    }
  }

  std::vector<size_t> Match(const std::string& source_ref, const std::string& target_ref, int index) const {
    std::vector<size_t> found;
    const auto [begin, end] = Range(source_ref, target_ref, index);
    for (auto e = begin; e != end; ++e) found.push_back(e->transition);
    std::sort(found.begin(), found.end());  // model order (a range without #N is sorted by index first)
    return found;
  }

  int PairCount(size_t i) const {
    const Transition& t = chart_.transitions[i];
    return pair_counts_.at({t.source, t.target});
  }

  bool AnyState(const std::string& ref) const {
    return std::any_of(paths_.begin(), paths_.end(), [&](const std::string& p) { return PathMatches(p, ref); });
  }

  const std::string& path(StateId s) const { return paths_[static_cast<size_t>(s)]; }

  std::string Key(size_t i) const {
    const Transition& t = chart_.transitions[i];
    const std::string& source = path(t.source);
    const std::string& target = path(t.target);
    const size_t source_pieces = Pieces(source);
    const size_t target_pieces = Pieces(target);
    const int index = PairCount(i) > 1 ? t.index + 1 : 0;
    const std::string tail = index > 0 ? " #" + std::to_string(index) : "";
    const auto names = by_names_.find({chart_.state(t.source).name, chart_.state(t.target).name});
    for (size_t k = 1; k <= std::max(source_pieces, target_pieces); ++k) {
      const std::string_view s = *LastPieces(source, std::min(k, source_pieces));
      for (size_t j = 1; j <= std::min(k, target_pieces); ++j) {
        const std::string_view g = *LastPieces(target, j);
        const auto [begin, end] = RangeIn(*names, s, g, index);
        if (end - begin == 1) return std::string(s) + " -> " + std::string(g) + tail;
      }
    }
    return source + " -> " + target + tail;
  }

 private:
  /// A transition under the suffixes of its source and target paths at one level.
  struct Entry {
    std::string_view source;
    std::string_view target;
    int index;
    size_t transition;
  };
  using Names = std::pair<std::string, std::string>;
  using Level = std::vector<Entry>;
  using Iterator = Level::const_iterator;

  /// The transitions that `source_ref -> target_ref` (with `#index`, 0 = none) names, as a range of
  /// one level.
  std::pair<Iterator, Iterator> Range(const std::string& source_ref, const std::string& target_ref, int index) const {
    static const Level kNone;
    auto names = by_names_.find({LastComponent(source_ref), LastComponent(target_ref)});
    if (names == by_names_.end()) return {kNone.end(), kNone.end()};
    return RangeIn(*names, source_ref, target_ref, index);
  }

  /// Range() among the transitions of one pair of names (the refs' last components).
  std::pair<Iterator, Iterator> RangeIn(const std::pair<const Names, std::vector<size_t>>& names,
                                        std::string_view source, std::string_view target, int index) const {
    const Level& level = LevelOf(names.second, Pieces(source), Pieces(target));
    auto [begin, end] = std::equal_range(level.begin(), level.end(), Entry{source, target, 0, 0},
                                         [](const Entry& a, const Entry& b) {
                                           return std::tie(a.source, a.target) < std::tie(b.source, b.target);
                                         });
    if (index == 0) return {begin, end};
    return std::equal_range(begin, end, Entry{source, target, index - 1, 0},
                            [](const Entry& a, const Entry& b) { return a.index < b.index; });
  }

  /// The transitions of one pair of names whose source path has at least `source_pieces` pieces and
  /// whose target path at least `target_pieces`, sorted by those suffixes, then #N, then model order.
  /// Built on first use: a key needs only the few levels until it is unique.
  const Level& LevelOf(const std::vector<size_t>& transitions, size_t source_pieces, size_t target_pieces) const {
    auto [it, inserted] = levels_.try_emplace({&transitions, source_pieces, target_pieces});
    Level& level = it->second;
    if (!inserted) return level;
    for (size_t i : transitions) {
      const Transition& t = chart_.transitions[i];
      const std::optional<std::string_view> source = LastPieces(path(t.source), source_pieces);
      const std::optional<std::string_view> target = LastPieces(path(t.target), target_pieces);
      if (source && target) level.push_back(Entry{*source, *target, t.index, i});
    }
    std::sort(level.begin(), level.end(), [](const Entry& a, const Entry& b) {
      return std::tie(a.source, a.target, a.index, a.transition) < std::tie(b.source, b.target, b.index, b.transition);
    });
    return level;
  }

  const Statechart& chart_;
  std::vector<std::string> paths_;
  // Keyed by the last path components of source and target: a key's two refs end with those names,
  // so a match looks only at transitions between states of the same names.
  std::map<Names, std::vector<size_t>> by_names_;
  std::map<std::pair<StateId, StateId>, int> pair_counts_;
  // (the pair's transitions in by_names_, source pieces, target pieces) -> level.
  mutable std::map<std::tuple<const std::vector<size_t>*, size_t, size_t>, Level> levels_;
};

class Binder {
 public:
  Binder(const Statechart& chart, const Annotations& annotations, DiagnosticSink& sink)
      : index_(chart), annotations_(annotations), sink_(sink), out_(chart) {}

  Statechart Run() {
    out_.annotations_file = annotations_.file;
    out_.framework = annotations_.framework;
    out_.variables = annotations_.variables;
    out_.events = annotations_.events;
    out_.types = annotations_.types;
    out_.roles = annotations_.roles;
    for (const TransitionAnnotation& a : annotations_.transitions) Bind(a);
    Activities();
    return std::move(out_);
  }

 private:
  void Bind(const TransitionAnnotation& a) {
    std::vector<size_t> found = index_.Match(a.source_ref, a.target_ref, a.index);
    if (found.empty()) {
      Unmatched(a);
      return;
    }
    const Transition& first = out_.transitions[found[0]];
    const bool one_pair = std::all_of(found.begin(), found.end(), [&](size_t i) {
      return out_.transitions[i].source == first.source && out_.transitions[i].target == first.target;
    });
    if (found.size() > 1 && one_pair) {
      sink_.Error(a.key_range, "transition key '" + a.key + "' matches " + std::to_string(found.size()) +
                                   " transitions between the same states; add '#1' to '#" +
                                   std::to_string(found.size()) + "' as `kse scaffold` prints");
      return;
    }
    if (found.size() > 1) {
      std::vector<std::string> keys;
      for (size_t i : found) keys.push_back(index_.Key(i));
      sink_.Error(a.key_range, "ambiguous transition key '" + a.key + "': it matches " + QuotedList(keys));
      return;
    }
    const size_t i = found[0];
    auto [it, inserted] = bound_.emplace(i, a.key_range.begin.line);
    if (!inserted) {
      sink_.Error(a.key_range, "transition '" + index_.Key(i) + "' is already annotated on line " +
                                   std::to_string(it->second));
      return;
    }
    Transition& t = out_.transitions[i];
    t.expr_origin = a.text_range;
    if (a.expr && !a.expr->empty()) {
      t.expr = a.expr;
      t.expr_text = FormatTransExpr(*a.expr);
    }
  }

  void Unmatched(const TransitionAnnotation& a) {
    for (const std::string* ref : {&a.source_ref, &a.target_ref}) {
      if (!index_.AnyState(*ref)) {
        sink_.Error(a.key_range, "unknown state '" + *ref + "' in transition key '" + a.key + "'" +
                                     DidYouMean(LastComponent(*ref), StateNames()));
        return;
      }
    }
    if (a.index > 0 && !index_.Match(a.source_ref, a.target_ref, 0).empty()) {
      sink_.Error(a.key_range, "transition key '" + a.key + "': no transition #" + std::to_string(a.index) +
                                   " joins these states");
      return;
    }
    std::vector<std::string> keys;
    for (size_t i = 0; i < out_.transitions.size() && keys.size() < 5; ++i) {
      if (PathMatches(index_.path(out_.transitions[i].source), a.source_ref)) keys.push_back(index_.Key(i));
    }
    sink_.Warning(a.key_range, "annotation key '" + a.key + "' matches no transition (stale)" +
                                   (keys.empty() ? "" : "; transitions from '" + a.source_ref + "': " + QuotedList(keys)));
  }

  std::vector<std::string> StateNames() const {
    std::vector<std::string> names;
    for (const State& s : out_.states) names.push_back(s.name);
    return names;
  }

  void Activities() {
    std::vector<std::string> activities;  // model order, for the "did you mean" list
    std::set<std::string> known;
    for (const State& s : out_.states) {
      if (s.kind != StateKind::kBasic) continue;
      const std::string name = ActivityName(s);
      if (known.insert(name).second) activities.push_back(name);
    }
    for (const ActivityBinding& b : annotations_.activities) {
      if (known.count(b.state) == 0) {
        sink_.Error(b.origin, "activity '" + b.state + "' is not a basic state of the model" +
                                  DidYouMean(b.state, activities));
        continue;
      }
      out_.activities.push_back(b);
    }
  }

  KeyIndex index_;
  const Annotations& annotations_;
  DiagnosticSink& sink_;
  Statechart out_;
  std::map<size_t, int> bound_;  // transition -> line of its key
};

}  // namespace

bool PathMatches(const std::string& path, const std::string& ref) {
  if (path == ref) return true;
  return path.size() > ref.size() && path.compare(path.size() - ref.size(), ref.size(), ref) == 0 &&
         path[path.size() - ref.size() - 1] == '/';
}

std::vector<size_t> MatchTransitionKey(const Statechart& chart, const std::string& source_ref,
                                       const std::string& target_ref, int index) {
  return KeyIndex(chart).Match(source_ref, target_ref, index);
}

int PairCount(const Statechart& chart, size_t i) { return KeyIndex(chart).PairCount(i); }

std::vector<std::string> TransitionKeys(const Statechart& chart) {
  const KeyIndex index(chart);
  std::vector<std::string> keys;
  for (size_t i = 0; i < chart.transitions.size(); ++i) keys.push_back(index.Key(i));
  return keys;
}

struct TransitionKeyIndex::Index {
  KeyIndex keys;
};

TransitionKeyIndex::TransitionKeyIndex(const Statechart& chart) : index_(new Index{KeyIndex(chart)}) {}

TransitionKeyIndex::~TransitionKeyIndex() = default;

std::string TransitionKeyIndex::Key(size_t i) const { return index_->keys.Key(i); }

std::vector<size_t> TransitionKeyIndex::Match(const std::string& source_ref, const std::string& target_ref,
                                              int index) const {
  return index_->keys.Match(source_ref, target_ref, index);
}

std::string ActivityName(const State& state) {
  const size_t hash = state.name.find('#');
  return hash == std::string::npos ? state.name : state.name.substr(0, hash);
}

std::optional<Statechart> BindAnnotations(const Statechart& chart, const Annotations& annotations,
                                          DiagnosticSink& sink) {
  if (chart.states.empty()) return std::nullopt;
  return Binder(chart, annotations, sink).Run();
}

}  // namespace kse
