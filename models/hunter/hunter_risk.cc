// hunter_risk.cc: the expected score of a step onto a square the percepts do not prove safe.
//
// When nothing safe is left, the hunter may step onto an unproven square next to the safe region.
// Its worth is computed, not guessed: caves consistent with every percept so far are drawn from the
// exact posterior (the frontier's pit assignments enumerated and weighted, pits elsewhere with their
// prior 0.2, the wumpus uniform over its candidates, the gold uniform over the squares not visited),
// and in each the step and a safe continuation after it (grab, go home, explore, shoot, climb, the
// queries and commands the statechart uses) are played out on a copy of this knowledge. The mean
// score, deaths at -1000 included, is weighed against climbing out now.
#include <algorithm>
#include <cstdint>
#include <vector>

#include "hunter_knowledge.h"

namespace hunter {
namespace {

constexpr int kSamples = 100;        // caves drawn per candidate square (200 and 800 scored the same)
constexpr int kMaxFrontier = 14;     // beyond: 2^14 assignments to weigh; no risk is taken
constexpr double kMaxDeath = 0.5;    // at >= 1/2 a step cannot gain: it loses 1000 more often than it wins
constexpr int kRolloutMoves = 400;   // a safe continuation ends long before (it never loops)

// splitmix64: a deterministic generator of our own (the simulator's rand() stays untouched).
struct Random {
  std::uint64_t state;
  std::uint64_t Next() {
    std::uint64_t z = (state += 0x9e3779b97f4a7c15ull);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
    return z ^ (z >> 31);
  }
  double Uniform() { return static_cast<double>(Next() >> 11) * (1.0 / 9007199254740992.0); }
  int Below(int n) { return static_cast<int>(Next() % static_cast<std::uint64_t>(n)); }
};

Location Ahead(const Location& from, Orientation facing) {
  switch (facing) {
    case RIGHT: return Location(from.X + 1, from.Y);
    case UP: return Location(from.X, from.Y + 1);
    case LEFT: return Location(from.X - 1, from.Y);
    case DOWN: return Location(from.X, from.Y - 1);
  }
  return from;
}

}  // namespace

// One cave drawn from the posterior.
struct HunterKnowledge::Cave {
  int size = 4;
  std::vector<char> pit;  // (y * (size + 2) + x)
  Location wumpus{0, 0};  // (0,0): none alive
  Location gold{0, 0};

  bool Inside(const Location& q) const { return q.X >= 1 && q.Y >= 1 && q.X <= size && q.Y <= size; }
  bool Pit(const Location& q) const {
    return Inside(q) && pit[static_cast<size_t>(q.Y * (size + 2) + q.X)] != 0;
  }
};

namespace {

// The hunter's play in a drawn cave: the simulator's rules and scores.
struct Play {
  using Cave = HunterKnowledge::Cave;
  Location here{1, 1};
  Orientation facing = RIGHT;
  bool arrow = true;
  bool arrow_at_start = true;
  bool gold = false;
  bool alive = true;
  bool out = false;
  bool wumpus_alive = true;
  int actions = 0;

  Percept Sense(const Cave& cave, bool bump, bool scream) const {
    bool stench = false;
    bool breeze = false;
    for (int o = 0; o < 4; ++o) {
      const Location n = Ahead(here, static_cast<Orientation>(o));
      if (cave.Pit(n)) breeze = true;
      if (wumpus_alive && n == cave.wumpus) stench = true;
    }
    if (wumpus_alive && here == cave.wumpus) stench = true;
    return Percept(stench, breeze, !gold && here == cave.gold, bump, scream);
  }
  int Score() const {
    int score = -actions;
    if (arrow_at_start && !arrow) score -= 9;
    if (gold && out) score += 1000;
    if (!alive) score -= 1000;
    return score;
  }
  // Does `action`; returns the percept that follows.
  Percept Do(const Cave& cave, Action action) {
    ++actions;
    bool bump = false;
    bool scream = false;
    switch (action) {
      case GOFORWARD: {
        const Location next = Ahead(here, facing);
        if (cave.Inside(next)) {
          here = next;
        } else {
          bump = true;
        }
        if (cave.Pit(here) || (wumpus_alive && here == cave.wumpus)) alive = false;
        break;
      }
      case TURNLEFT: facing = TurnedLeft(facing); break;
      case TURNRIGHT: facing = TurnedRight(facing); break;
      case GRAB:
        if (here == cave.gold) gold = true;
        break;
      case SHOOT:
        if (arrow) {
          arrow = false;
          for (Location q = Ahead(here, facing); cave.Inside(q); q = Ahead(q, facing)) {
            if (wumpus_alive && q == cave.wumpus) {
              wumpus_alive = false;
              scream = true;
            }
          }
        }
        break;
      case CLIMB:
        if (here == Location(1, 1)) out = true;
        break;
    }
    return Sense(cave, bump, scream);
  }
};

}  // namespace

// The safe continuation the rollouts play: the statechart's policy without its risk branch.
Action HunterKnowledge::SafeMove() {
  if (GlitterHere() && !HasGold()) return Grab();
  if (HasGold()) return NextMoveHome();
  if (GoldWithinReach()) return NextGoldMove();
  if (SafeUnvisitedReachable()) return NextExploreMove();
  if (ShotWorthIt()) return NextShootMove();
  return NextMoveHome();
}

HunterKnowledge::Risk HunterKnowledge::BestRisk() const {
  const RiskKey key{visited_, breeze_, stench_, wumpus_free_seen_, shot_rays_, size_, known_extent_,
                    has_arrow_, has_gold_, wumpus_dead_};
  if (risk_cached_ && key == risk_key_) return risk_;
  risk_key_ = key;
  risk_cached_ = true;
  risk_ = EvaluateRisk();
  return risk_;
}

bool HunterKnowledge::RiskWorthIt() const {
  const Risk risk = BestRisk();
  return risk.square != Location(0, 0) && risk.gain > 0;
}

HunterKnowledge::Risk HunterKnowledge::EvaluateRisk() const {
  Risk none;
  if (has_gold_) return none;
  // The cave's side: the one learned, else the default 4 (or what the visits prove, if more).
  const int side = size_ > 0 ? size_ : std::max(4, known_extent_);
  if (side > 6) return none;
  const auto inside = [side](const Location& q) { return q.X >= 1 && q.Y >= 1 && q.X <= side && q.Y <= side; };
  // The frontier (unproven squares next to a visited one) and the weights of its pit assignments
  // that explain every breeze.
  std::vector<Location> frontier;
  std::vector<Location> breezy;
  std::vector<Location> open_squares;  // unproven, off the frontier: pits with the prior
  std::vector<Location> unvisited;
  for (int y = 1; y <= side; ++y) {
    for (int x = 1; x <= side; ++x) {
      const Location q(x, y);
      if (VisitedAt(q)) {
        if (BreezeAt(q)) breezy.push_back(q);
        continue;
      }
      unvisited.push_back(q);
      if (PitFree(q)) continue;
      bool next_to_visited = false;
      for (int o = 0; o < 4; ++o) {
        const Location v = Ahead(q, static_cast<Orientation>(o));
        if (inside(v) && VisitedAt(v)) next_to_visited = true;
      }
      (next_to_visited ? frontier : open_squares).push_back(q);
    }
  }
  if (unvisited.empty() || static_cast<int>(frontier.size()) > kMaxFrontier) return none;
  std::vector<std::uint32_t> masks;
  std::vector<double> cumulative;
  double total = 0;
  for (std::uint32_t mask = 0; mask < (1u << frontier.size()); ++mask) {
    bool consistent = true;
    for (const Location& v : breezy) {
      bool explained = false;
      for (size_t i = 0; i < frontier.size() && !explained; ++i) {
        explained = (mask >> i & 1u) != 0 && Adjacent(frontier[i], v);
      }
      if (!explained) {
        consistent = false;
        break;
      }
    }
    if (!consistent) continue;
    double weight = 1;
    for (size_t i = 0; i < frontier.size(); ++i) weight *= (mask >> i & 1u) ? 0.2 : 0.8;
    total += weight;
    masks.push_back(mask);
    cumulative.push_back(total);
  }
  if (masks.empty()) return none;
  std::vector<Location> wumpus_squares;
  if (!wumpus_dead_) {
    for (int y = 1; y <= side; ++y) {
      for (int x = 1; x <= side; ++x) {
        if (!WumpusFree(Location(x, y))) wumpus_squares.push_back(Location(x, y));
      }
    }
  }
  std::vector<Location> gold_squares;
  if (GoldLocated()) {
    gold_squares.push_back(gold_);
  } else {
    for (const Location& q : unvisited) {
      if (q != Location(1, 1)) gold_squares.push_back(q);
    }
  }
  if (gold_squares.empty()) return none;
  // Climbing out now: the walk home and CLIMB.
  const Plan home = PlanHome();
  const double give_up = AtHome() ? -1.0 : -(home.cost + 1.0);

  const std::uint64_t seed = visited_ * 31 + breeze_ * 7 + stench_ * 3 + shot_rays_;
  const size_t stride = static_cast<size_t>(side + 2);
  Risk best;
  for (int y = 1; y <= side; ++y) {
    for (int x = 1; x <= side; ++x) {
      const Location q(x, y);
      if (VisitedAt(q) || Safe(q) || !MayExist(q)) continue;
      const double death = DeathRisk(q);
      if (death >= kMaxDeath) continue;
      const Plan approach = PlanStepOnto(q);
      if (!approach.found) continue;
      // The caves where the step onto q survives: the frontier's assignments without a pit on q,
      // the wumpus elsewhere. Dying is scored exactly (its chance is DeathRisk), so only the
      // living outcome is sampled.
      std::uint32_t q_bit = 0;
      for (size_t i = 0; i < frontier.size(); ++i) {
        if (frontier[i] == q) q_bit = 1u << i;
      }
      std::vector<double> live_cumulative(masks.size());
      double live_total = 0;
      for (size_t m = 0; m < masks.size(); ++m) {
        if ((masks[m] & q_bit) == 0) live_total += cumulative[m] - (m > 0 ? cumulative[m - 1] : 0);
        live_cumulative[m] = live_total;
      }
      std::vector<Location> wumpus_elsewhere;
      for (const Location& w : wumpus_squares) {
        if (w != q) wumpus_elsewhere.push_back(w);
      }
      if (live_total <= 0 || (!wumpus_squares.empty() && wumpus_elsewhere.empty())) continue;
      Random random{seed};  // the same caves for every candidate: their differences are less noisy
      double sum = 0;
      for (int sample = 0; sample < kSamples; ++sample) {
        Cave cave;
        cave.size = side;
        cave.pit.assign(stride * stride, 0);
        const double draw = random.Uniform() * live_total;
        size_t pick = 0;
        while (pick + 1 < live_cumulative.size() &&
               (live_cumulative[pick] < draw || (masks[pick] & q_bit) != 0)) {
          ++pick;
        }
        for (size_t i = 0; i < frontier.size(); ++i) {
          if (masks[pick] >> i & 1u) cave.pit[static_cast<size_t>(frontier[i].Y) * stride + static_cast<size_t>(frontier[i].X)] = 1;
        }
        for (const Location& o : open_squares) {
          if (random.Uniform() < 0.2 && o != q) cave.pit[static_cast<size_t>(o.Y) * stride + static_cast<size_t>(o.X)] = 1;
        }
        if (!wumpus_elsewhere.empty()) {
          cave.wumpus = wumpus_elsewhere[static_cast<size_t>(random.Below(static_cast<int>(wumpus_elsewhere.size())))];
        }
        cave.gold = gold_squares[static_cast<size_t>(random.Below(static_cast<int>(gold_squares.size())))];
        sum += Rollout(cave, q);
      }
      const double dead = -1000.0 - (approach.cost + 1);
      const double gain = (1 - death) * (sum / kSamples) + death * dead - give_up;
      if (best.square == Location(0, 0) || gain > best.gain) best = Risk{q, death, approach.cost + 1, gain};
    }
  }
  return best;
}

// The score from here on in `cave`: onto `target` over safe squares, then the safe continuation.
double HunterKnowledge::Rollout(const Cave& cave, const Location& target) const {
  HunterKnowledge k = *this;
  Play play;
  play.here = here_;
  play.facing = facing_;
  play.arrow = has_arrow_;
  play.arrow_at_start = has_arrow_;
  play.wumpus_alive = !wumpus_dead_;
  bool entered = false;
  for (int move = 0; move < kRolloutMoves && play.alive && !play.out; ++move) {
    Action action;
    if (!entered) {
      action = k.NextStepOnto(target);
      if (action == CLIMB && !k.AtHome()) return -1000;  // cannot happen: the approach was planned
    } else {
      action = k.SafeMove();
    }
    const Percept percept = play.Do(cave, action);
    if (play.here == target) entered = true;
    if (action == CLIMB && play.here == Location(1, 1)) break;
    k.Update(percept);
  }
  return play.Score();
}

}  // namespace hunter
