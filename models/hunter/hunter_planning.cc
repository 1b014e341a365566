// hunter_planning.cc: safe paths over (square, heading), the shots that open squares, and the
// commands that turn a plan into the next action.
#include "hunter_knowledge.h"

#include <algorithm>
#include <vector>

#include "hunter_board.h"

namespace hunter {

using board::Mask;
using board::kBoardSide;
using board::Step;
using board::OnBoard;
using board::Bit;
using board::kHome;
using board::Neighbours;
using board::Forward;
using board::Back;
using board::LeftOf;
using board::RightOf;
using board::Count;

bool HunterKnowledge::ShotUnlocks(const Location& from, Orientation facing,
                                  bool visited_too) const {
  if (!has_arrow_ || wumpus_dead_) return false;
  for (Location q = Step(from, facing); MayExist(q); q = Step(q, facing)) {
    if (Blocked(q, visited_too)) return true;
  }
  return false;
}

// Breadth-first search over (square, heading); every action costs 1, so the first goal state
// reached is a cheapest one. Only safe squares are entered.
template <typename Goal>
HunterKnowledge::Plan HunterKnowledge::PlanTo(const Goal& goal) const {
  const int side = std::max(cap_, kBoardSide);
  auto index = [side](const Location& l, Orientation o) {
    return (static_cast<size_t>(l.Y * side + l.X)) * 4 + static_cast<size_t>(o);
  };
  const size_t nodes = static_cast<size_t>(side) * static_cast<size_t>(side) * 4;
  seen_.assign(nodes, 0);
  queue_.resize(nodes + 1);
  size_t head = 0;
  size_t tail = 0;
  queue_[tail++] = Node{here_, facing_, CLIMB, 0};
  seen_[index(here_, facing_)] = 1;
  while (head < tail) {
    const Node node = queue_[head++];
    if (goal(node.square, node.facing)) return Plan{true, node.first, node.cost};
    const Location ahead = Step(node.square, node.facing);
    const Node next[] = {
        Node{ahead, node.facing, GOFORWARD, node.cost + 1},
        Node{node.square, TurnedLeft(node.facing), TURNLEFT, node.cost + 1},
        Node{node.square, TurnedRight(node.facing), TURNRIGHT, node.cost + 1},
    };
    for (const Node& candidate : next) {
      if (!MayExist(candidate.square) || !Safe(candidate.square)) continue;
      const size_t key = index(candidate.square, candidate.facing);
      if (seen_[key]) continue;
      seen_[key] = 1;
      Node queued = candidate;
      if (node.cost > 0) queued.first = node.first;
      queue_[tail++] = queued;
    }
  }
  return Plan{};
}

// ---- The board's searches ---------------------------------------------------------------
// PlanTo's breadth-first search enqueues the successors of a node in the order forward, left,
// right, so the nodes of one cost come in three runs by their first action (forward's first).
// A node of cost d is in forward's run iff it is d - 1 from the forward successor of the start,
// else in left's iff d - 1 from the left one (induction over d). So PlanTo returns the first
// action whose successor lies one less from the goal than the start does: BoardPlan grows the
// set of nodes within k actions of the goal, backwards, by masks, until it holds the start.

bool HunterKnowledge::BoardReady() const { return fast_ && (safe_ & Bit(here_)) != 0; }

HunterKnowledge::Mask HunterKnowledge::Reachable() const {
  const Mask start = Bit(here_);
  if (reach_key_ == safe_ && (reach_ & start) != 0) return reach_;
  Mask reach = start;
  for (;;) {
    const Mask grown = (reach | Neighbours(reach)) & safe_;
    if (grown == reach) break;
    reach = grown;
  }
  reach_key_ = safe_;
  reach_ = reach;
  return reach;
}

HunterKnowledge::Plan HunterKnowledge::BoardPlan(const Masks& goal, PlanCache* cache) const {
  const Mask start = Bit(here_);
  const size_t facing = static_cast<size_t>(facing_);
  if ((goal[facing] & start) != 0) return Plan{true, CLIMB, 0};
  PlanCache local;
  PlanCache& c = cache != nullptr ? *cache : local;
  if (c.count == 0 || c.safe != safe_ || c.goal != goal) {
    c.goal = goal;
    c.safe = safe_;
    for (size_t o = 0; o < 4; ++o) c.layers[0][o] = goal[o] & safe_;
    c.count = 1;
    const Masks& first = c.layers[0];
    c.complete = (first[0] | first[1] | first[2] | first[3]) == 0;
  }
  // layers[k]: the nodes at most k actions from a goal node; grown until it holds the start
  // (the first layers are kept in the cache, later ones only while this search needs them).
  Masks within = c.layers[0];
  int cost = 1;
  for (;; ++cost) {
    Masks next;
    if (cost < c.count) {
      next = c.layers[static_cast<size_t>(cost)];
    } else {
      if (c.complete) return Plan{};
      for (int o = 0; o < 4; ++o) {
        const size_t i = static_cast<size_t>(o);
        next[i] = within[i] | within[static_cast<size_t>(LeftOf(o))] |
                  within[static_cast<size_t>(RightOf(o))] | (Back(within[i], o) & safe_);
      }
      if (next == within) {  // every node that can reach the goal is in
        if (cost == c.count) c.complete = true;
        return Plan{};
      }
      if (cost == c.count && c.count < kCachedLayers) {
        c.layers[static_cast<size_t>(c.count++)] = next;
      }
    }
    if ((next[facing] & start) != 0) break;
    within = next;
  }
  Action first = TURNRIGHT;
  if ((within[facing] & Forward(start, facing_)) != 0) {
    first = GOFORWARD;
  } else if ((within[static_cast<size_t>(LeftOf(facing_))] & start) != 0) {
    first = TURNLEFT;
  }
  return Plan{true, first, cost};
}

HunterKnowledge::Plan HunterKnowledge::BoardPlanToSquares(Mask goal, PlanCache* cache) const {
  return BoardPlan(Masks{goal, goal, goal, goal}, cache);
}

HunterKnowledge::Mask HunterKnowledge::BlockedMask(bool visited_too) const {
  return (visited_too ? exist_ : exist_ & ~visited_) & pit_free_mask_ & candidates_;
}

// The squares from which a shot along some heading crosses a blocked square (per heading).
HunterKnowledge::Mask HunterKnowledge::ShootersMask(bool visited_too) const {
  const Mask blocked = BlockedMask(visited_too);
  Mask shooters = 0;
  for (int o = 0; o < 4; ++o) {
    for (Mask m = Back(blocked, o) & exist_; m != 0; m = Back(m, o) & exist_) shooters |= m;
  }
  return shooters;
}

HunterKnowledge::Plan HunterKnowledge::PlanHome() const {
  if (BoardReady()) return BoardPlanToSquares(kHome, &home_plans_);
  return PlanTo([](const Location& q, Orientation) { return q == Location(1, 1); });
}

HunterKnowledge::Plan HunterKnowledge::PlanExplore() const {
  if (BoardReady()) return BoardPlanToSquares(~visited_, &explore_plans_);
  return PlanTo([this](const Location& q, Orientation) { return !VisitedAt(q); });
}

HunterKnowledge::Plan HunterKnowledge::PlanGold() const {
  if (BoardReady()) return BoardPlanToSquares(OnBoard(gold_) ? Bit(gold_) : 0, nullptr);
  return PlanTo([this](const Location& q, Orientation) { return q == gold_; });
}

// ---- Queries and commands -----------------------------------------------------------------

bool HunterKnowledge::SafeUnvisitedReachable() const {
  if (BoardReady()) return (Bit(here_) & ~visited_) != 0 || (Reachable() & ~visited_) != 0;
  return PlanTo([this](const Location& q, Orientation) { return !VisitedAt(q); }).found;
}

bool HunterKnowledge::ShotWorthIt() const { return ShotOpens(false); }

bool HunterKnowledge::ShotOpens(bool visited_too) const {
  if (!has_arrow_ || wumpus_dead_) return false;
  if (BoardReady()) return (Reachable() & ShootersMask(visited_too)) != 0;
  return PlanTo([this, visited_too](const Location& q, Orientation o) {
           return ShotUnlocks(q, o, visited_too);
         }).found;
}

Action HunterKnowledge::NextExploreMove() {
  const Plan plan = PlanExplore();
  if (!plan.found) return NextMoveHome();
  return Do(plan.first);
}

Action HunterKnowledge::NextMoveHome() {
  if (AtHome()) return Do(CLIMB);
  const Plan plan = PlanHome();
  // Every visited square is safe, so the way back exists; CLIMB only if the knowledge is broken.
  return Do(plan.found ? plan.first : CLIMB);
}

// Among the shots that open something, the one that opens the most squares on average: a
// kill (chance: candidates on the ray / all candidates) opens every blocked square, a miss
// only the blocked squares on the ray. Ties go to the cheaper walk.
Action HunterKnowledge::NextShootMove() { return ShootMove(false); }

Action HunterKnowledge::ShootMove(bool visited_too) {
  if (!has_arrow_ || wumpus_dead_ || wumpus_open_ || candidate_count_ == 0) {
    return NextMoveHome();
  }
  if (BoardReady()) return BoardShootMove(visited_too);
  int blocked_total = 0;
  const int extent = Extent();
  for (int y = 1; y <= extent; ++y) {
    for (int x = 1; x <= extent; ++x) {
      if (Blocked(Location(x, y), visited_too)) ++blocked_total;
    }
  }
  double best_value = 0;
  Plan best;
  for (int y = 1; y <= extent; ++y) {
    for (int x = 1; x <= extent; ++x) {
      for (int o = 0; o < 4; ++o) {
        const Location from(x, y);
        const Orientation facing = static_cast<Orientation>(o);
        if (!Safe(from) || !ShotUnlocks(from, facing, visited_too)) continue;
        int on_ray = 0;
        int blocked_on_ray = 0;
        for (Location q = Step(from, facing); MayExist(q); q = Step(q, facing)) {
          if (!WumpusFree(q)) ++on_ray;
          if (Blocked(q, visited_too)) ++blocked_on_ray;
        }
        const double kill = static_cast<double>(on_ray) / candidate_count_;
        const double value = kill * blocked_total + (1 - kill) * blocked_on_ray;
        if (value + 1e-9 < best_value) continue;
        const Plan plan = PlanTo([&](const Location& q, Orientation f) {
          return q == from && f == facing;
        });
        if (!plan.found) continue;
        if (value > best_value + 1e-9 || !best.found || plan.cost < best.cost) {
          best_value = value;
          best = plan;
        }
      }
    }
  }
  if (!best.found) return NextMoveHome();
  return Do(best.cost == 0 ? SHOOT : best.first);
}

// ShootMove on the board: the same candidates in the same order with the same arithmetic; the
// walk's cost from one forward search (every node's distance from the start), the chosen
// walk's first action from BoardPlan.
Action HunterKnowledge::BoardShootMove(bool visited_too) {
  const Mask blocked = BlockedMask(visited_too);
  const int blocked_total = Count(blocked);
  // shooters[o]: the squares whose shot along o crosses a blocked square (ShotUnlocks).
  Masks shooters{};
  for (int o = 0; o < 4; ++o) {
    Mask& from = shooters[static_cast<size_t>(o)];
    for (Mask m = Back(blocked, o) & exist_; m != 0; m = Back(m, o) & exist_) from |= m;
    from &= safe_;
  }
  // distance[o][bit]: actions from (here, facing) to (square bit, heading o); -1: unreachable.
  // One forward search, made when the first candidate needs it.
  std::array<std::array<signed char, 64>, 4> distance;
  bool searched = false;
  const auto search = [&] {
    for (auto& row : distance) row.fill(-1);
    Masks layer{};
    layer[static_cast<size_t>(facing_)] = Bit(here_);
    Masks seen = layer;
    for (int cost = 0; (layer[0] | layer[1] | layer[2] | layer[3]) != 0; ++cost) {
      Masks next{};
      for (int o = 0; o < 4; ++o) {
        const size_t i = static_cast<size_t>(o);
        for (Mask m = layer[i]; m != 0; m &= m - 1) {
          distance[i][static_cast<size_t>(__builtin_ctzll(m))] = static_cast<signed char>(cost);
        }
        next[i] |= Forward(layer[i], o) & safe_;
        next[static_cast<size_t>(LeftOf(o))] |= layer[i];
        next[static_cast<size_t>(RightOf(o))] |= layer[i];
      }
      for (size_t i = 0; i < 4; ++i) {
        next[i] &= ~seen[i];
        seen[i] |= next[i];
      }
      layer = next;
    }
    searched = true;
  };
  double best_value = 0;
  bool best_found = false;
  int best_cost = 0;
  Masks best_node{};
  // The squares in row-major order (bit order), as ShootMove's loops visit them.
  for (Mask squares = shooters[0] | shooters[1] | shooters[2] | shooters[3]; squares != 0;
       squares &= squares - 1) {
    const int index = __builtin_ctzll(squares);
    const Mask from = Mask{1} << index;
    for (int o = 0; o < 4; ++o) {
      if ((shooters[static_cast<size_t>(o)] & from) == 0) continue;
      int on_ray = 0;
      int blocked_on_ray = 0;
      for (Mask q = Forward(from, o) & exist_; q != 0; q = Forward(q, o) & exist_) {
        if ((candidates_ & q) != 0) ++on_ray;
        if ((blocked & q) != 0) ++blocked_on_ray;
      }
      const double kill = static_cast<double>(on_ray) / candidate_count_;
      const double value = kill * blocked_total + (1 - kill) * blocked_on_ray;
      if (value + 1e-9 < best_value) continue;
      if (!searched) search();
      const int cost = distance[static_cast<size_t>(o)][static_cast<size_t>(index)];
      if (cost < 0) continue;
      if (value > best_value + 1e-9 || !best_found || cost < best_cost) {
        best_value = value;
        best_found = true;
        best_cost = cost;
        best_node = Masks{};
        best_node[static_cast<size_t>(o)] = from;
      }
    }
  }
  if (!best_found) return NextMoveHome();
  return Do(best_cost == 0 ? SHOOT : BoardPlan(best_node, nullptr).first);
}

Action HunterKnowledge::NextMoveTowards(const Location& target) {
  const Plan plan = PlanTo([&target](const Location& q, Orientation) { return q == target; });
  if (!plan.found || plan.cost == 0) return NextMoveHome();
  return Do(plan.first);
}

Action HunterKnowledge::NextRiskyMove() { return NextStepOnto(BestRisk().square); }

Action HunterKnowledge::NextStepOnto(const Location& target) {
  if (!MayExist(target) || VisitedAt(target)) return NextMoveHome();
  const Plan plan = PlanStepOnto(target);
  if (!plan.found) return NextMoveHome();
  return Do(plan.cost == 0 ? GOFORWARD : plan.first);
}

HunterKnowledge::Plan HunterKnowledge::PlanStepOnto(const Location& target) const {
  return PlanTo([&target](const Location& q, Orientation o) { return Step(q, o) == target; });
}

bool HunterKnowledge::GoldWithinReach() const {
  if (!GoldLocated() || has_gold_) return false;
  if (BoardReady() && OnBoard(gold_)) {
    if (gold_ == here_ || (Reachable() & Bit(gold_)) != 0) return true;
    return ShotOpens(true);
  }
  return PlanGold().found || ShotOpens(true);
}

Action HunterKnowledge::NextGoldMove() {
  const Plan plan = PlanGold();
  if (plan.found) return Do(plan.first);
  return ShootMove(true);
}

}  // namespace hunter
