// hunter_knowledge.cc: percept bookkeeping, pit and wumpus inference, safe-path planning.
#include "hunter_knowledge.h"

#include <algorithm>
#include <deque>

namespace hunter {
namespace {

Location Step(const Location& from, Orientation facing) {
  switch (facing) {
    case RIGHT: return Location(from.X + 1, from.Y);
    case UP: return Location(from.X, from.Y + 1);
    case LEFT: return Location(from.X - 1, from.Y);
    case DOWN: return Location(from.X, from.Y - 1);
  }
  return from;
}

bool Near(const Location& a, const Location& b) { return a == b || Adjacent(a, b); }

}  // namespace

HunterKnowledge::HunterKnowledge(int world_size)
    : size_(world_size > 0 ? world_size : 0),
      known_extent_(1),
      cap_(std::max(world_size, 6) + 2) {
  cells_.assign(static_cast<size_t>(cap_) * static_cast<size_t>(cap_), Cell());
  StartTry();
}

void HunterKnowledge::StartTry() {
  here_ = Location(1, 1);
  facing_ = RIGHT;
  has_arrow_ = true;
  has_gold_ = false;
  wumpus_dead_ = false;
  glitter_here_ = false;
  pending_ = false;
  Recompute();
}

Action HunterKnowledge::Do(Action action) {
  last_ = action;
  pending_ = true;
  return action;
}

void HunterKnowledge::Update(const Percept& percept) {
  if (pending_) {
    switch (last_) {
      case GOFORWARD:
        if (!percept.Bump) {
          here_ = Step(here_, facing_);
        } else if (facing_ == RIGHT) {
          size_ = here_.X;  // the world is square: one wall gives its size
        } else if (facing_ == UP) {
          size_ = here_.Y;
        }
        break;
      case TURNLEFT: facing_ = TurnedLeft(facing_); break;
      case TURNRIGHT: facing_ = TurnedRight(facing_); break;
      case GRAB:
        if (glitter_here_) has_gold_ = true;
        break;
      case SHOOT:
        if (has_arrow_) {
          has_arrow_ = false;
          if (!wumpus_dead_) shots_.push_back(Shot{here_, facing_, percept.Scream});
          if (percept.Scream) wumpus_dead_ = true;
        }
        break;
      case CLIMB: break;
    }
    pending_ = false;
  }
  known_extent_ = std::max({known_extent_, here_.X, here_.Y});
  Grow(std::max(known_extent_, size_));
  Cell& cell = At(here_);
  cell.visited = true;
  cell.breeze = percept.Breeze;
  cell.stench = percept.Stench;
  if (!wumpus_dead_) cell.wumpus_free_seen = true;  // alive here, so no live wumpus here
  glitter_here_ = percept.Glitter;
  if (percept.Glitter) gold_ = here_;  // it is back there in every later try
  Recompute();
}

int HunterKnowledge::Extent() const { return size_ > 0 ? size_ : known_extent_ + 1; }

bool HunterKnowledge::MayExist(const Location& square) const {
  const int limit = Extent();
  return square.X >= 1 && square.Y >= 1 && square.X <= limit && square.Y <= limit;
}

const HunterKnowledge::Cell& HunterKnowledge::At(const Location& square) const {
  return cells_[static_cast<size_t>(square.Y * cap_ + square.X)];
}

HunterKnowledge::Cell& HunterKnowledge::At(const Location& square) {
  return cells_[static_cast<size_t>(square.Y * cap_ + square.X)];
}

// Keeps every square up to `coordinate` + 1 (and its neighbours) inside the grid.
void HunterKnowledge::Grow(int coordinate) {
  if (coordinate + 3 <= cap_) return;
  int cap = cap_;
  while (coordinate + 3 > cap) cap *= 2;
  std::vector<Cell> cells(static_cast<size_t>(cap) * static_cast<size_t>(cap));
  for (int y = 0; y < cap_; ++y) {
    for (int x = 0; x < cap_; ++x) {
      cells[static_cast<size_t>(y * cap + x)] = cells_[static_cast<size_t>(y * cap_ + x)];
    }
  }
  cells_.swap(cells);
  cap_ = cap;
}

bool HunterKnowledge::OnRay(const Shot& shot, const Location& square) const {
  switch (shot.facing) {
    case RIGHT: return square.Y == shot.from.Y && square.X > shot.from.X;
    case UP: return square.X == shot.from.X && square.Y > shot.from.Y;
    case LEFT: return square.Y == shot.from.Y && square.X < shot.from.X;
    case DOWN: return square.X == shot.from.X && square.Y < shot.from.Y;
  }
  return false;
}

// Pits: a square is pit-free iff visited or next to a visited square without breeze. Nothing
// else proves it: putting a pit on every other square satisfies every breeze seen.
// Wumpus: one square; it is next to (or on) every square that stank and next to none that did
// not, never where we stood while it lived, on the ray of a shot that screamed and off the ray
// of one that did not.
void HunterKnowledge::Recompute() {
  const size_t n = static_cast<size_t>(cap_) * static_cast<size_t>(cap_);
  pit_free_.assign(n, 0);
  wumpus_candidate_.assign(n, 0);
  candidate_count_ = 0;
  candidate_ = Location();
  bool any_stench = false;
  std::vector<Location> visited;
  const int extent = Extent();
  for (int y = 1; y <= extent; ++y) {
    for (int x = 1; x <= extent; ++x) {
      const Location square(x, y);
      if (At(square).visited) {
        visited.push_back(square);
        any_stench = any_stench || At(square).stench;
      }
    }
  }
  for (int y = 1; y <= extent; ++y) {
    for (int x = 1; x <= extent; ++x) {
      const Location q(x, y);
      const size_t index = static_cast<size_t>(y * cap_ + x);
      const Cell& cell = At(q);
      bool pit_free = cell.visited || q == Location(1, 1);
      bool candidate = q != Location(1, 1) && !cell.wumpus_free_seen;
      for (const Location& v : visited) {
        const Cell& seen = At(v);
        if (Adjacent(q, v) && !seen.breeze) pit_free = true;
        if (candidate && seen.stench != Near(q, v)) candidate = false;
      }
      for (const Shot& shot : shots_) {
        if (candidate && shot.scream != OnRay(shot, q)) candidate = false;
      }
      pit_free_[index] = pit_free ? 1 : 0;
      wumpus_candidate_[index] = candidate ? 1 : 0;
      if (candidate) {
        ++candidate_count_;
        candidate_ = q;
      }
    }
  }
  // With the size unknown and no stench yet, the wumpus may be beyond what we enumerate.
  wumpus_open_ = size_ == 0 && !any_stench;
}

bool HunterKnowledge::WumpusLocated() const { return !wumpus_open_ && candidate_count_ == 1; }

Location HunterKnowledge::WumpusLocation() const {
  return WumpusLocated() ? candidate_ : Location(0, 0);
}

bool HunterKnowledge::Visited(const Location& square) const {
  return MayExist(square) && At(square).visited;
}

bool HunterKnowledge::PitFree(const Location& square) const {
  return MayExist(square) && pit_free_[static_cast<size_t>(square.Y * cap_ + square.X)] != 0;
}

bool HunterKnowledge::WumpusFree(const Location& square) const {
  if (!MayExist(square)) return true;
  return wumpus_candidate_[static_cast<size_t>(square.Y * cap_ + square.X)] == 0;
}

bool HunterKnowledge::Safe(const Location& square) const {
  return PitFree(square) && (wumpus_dead_ || WumpusFree(square));
}

// With `visited_too`, a square visited in an earlier try counts as well: the wumpus lives again
// in every try, so the square where it died is closed until it is shot again (worth it on the
// way to a gold seen before).
bool HunterKnowledge::Blocked(const Location& square, bool visited_too) const {
  return MayExist(square) && (visited_too || !At(square).visited) && PitFree(square) &&
         !WumpusFree(square);
}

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
  const int side = cap_;
  auto index = [side](const Location& l, Orientation o) {
    return (static_cast<size_t>(l.Y * side + l.X)) * 4 + static_cast<size_t>(o);
  };
  struct Node {
    Location square;
    Orientation facing;
    Action first;
    int cost;
  };
  std::vector<char> seen(static_cast<size_t>(side) * static_cast<size_t>(side) * 4, 0);
  std::deque<Node> queue;
  queue.push_back(Node{here_, facing_, CLIMB, 0});
  seen[index(here_, facing_)] = 1;
  while (!queue.empty()) {
    const Node node = queue.front();
    queue.pop_front();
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
      if (seen[key]) continue;
      seen[key] = 1;
      Node queued = candidate;
      if (node.cost > 0) queued.first = node.first;
      queue.push_back(queued);
    }
  }
  return Plan{};
}

bool HunterKnowledge::SafeUnvisitedReachable() const {
  return PlanTo([this](const Location& q, Orientation) { return !At(q).visited; }).found;
}

bool HunterKnowledge::ShotWorthIt() const { return ShotOpens(false); }

bool HunterKnowledge::ShotOpens(bool visited_too) const {
  if (!has_arrow_ || wumpus_dead_) return false;
  return PlanTo([this, visited_too](const Location& q, Orientation o) {
           return ShotUnlocks(q, o, visited_too);
         }).found;
}

Action HunterKnowledge::NextExploreMove() {
  const Plan plan = PlanTo([this](const Location& q, Orientation) { return !At(q).visited; });
  if (!plan.found) return NextMoveHome();
  return Do(plan.first);
}

Action HunterKnowledge::NextMoveHome() {
  if (AtHome()) return Do(CLIMB);
  const Plan plan = PlanTo([](const Location& q, Orientation) { return q == Location(1, 1); });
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

Action HunterKnowledge::NextMoveTowards(const Location& target) {
  const Plan plan = PlanTo([&target](const Location& q, Orientation) { return q == target; });
  if (!plan.found || plan.cost == 0) return NextMoveHome();
  return Do(plan.first);
}

// Exact posterior over the unproven squares next to visited ones (the only squares a breeze
// seen can be about), enumerated; too many such squares (> 20) count as certain death.
double HunterKnowledge::DeathRisk(const Location& square) const {
  if (!MayExist(square)) return 0;
  if (Visited(square) || Safe(square)) return 0;
  std::vector<Location> frontier;
  const int extent = Extent();
  for (int y = 1; y <= extent; ++y) {
    for (int x = 1; x <= extent; ++x) {
      const Location q(x, y);
      if (At(q).visited || PitFree(q)) continue;
      bool next_to_visited = false;
      for (int o = 0; o < 4; ++o) {
        const Location v = Step(q, static_cast<Orientation>(o));
        if (MayExist(v) && At(v).visited) next_to_visited = true;
      }
      if (next_to_visited) frontier.push_back(q);
    }
  }
  double pit = 0.2;  // a square no breeze is about keeps the prior
  const auto it = std::find(frontier.begin(), frontier.end(), square);
  if (it != frontier.end()) {
    if (frontier.size() > 20) return 1;
    const size_t target = static_cast<size_t>(it - frontier.begin());
    std::vector<Location> breezy;
    for (int y = 1; y <= extent; ++y) {
      for (int x = 1; x <= extent; ++x) {
        const Location v(x, y);
        if (At(v).visited && At(v).breeze) breezy.push_back(v);
      }
    }
    double total = 0;
    double with_pit = 0;
    const unsigned long masks = 1ul << frontier.size();
    for (unsigned long mask = 0; mask < masks; ++mask) {
      bool consistent = true;
      for (const Location& v : breezy) {
        bool explained = false;
        for (size_t i = 0; i < frontier.size() && !explained; ++i) {
          explained = (mask >> i & 1ul) != 0 && Adjacent(frontier[i], v);
        }
        if (!explained) {
          consistent = false;
          break;
        }
      }
      if (!consistent) continue;
      double weight = 1;
      for (size_t i = 0; i < frontier.size(); ++i) weight *= (mask >> i & 1ul) ? 0.2 : 0.8;
      total += weight;
      if (mask >> target & 1ul) with_pit += weight;
    }
    pit = PitFree(square) ? 0 : (total > 0 ? with_pit / total : 1);
  } else if (PitFree(square)) {
    pit = 0;
  }
  double wumpus = 0;
  if (!wumpus_dead_ && !WumpusFree(square)) {
    wumpus = candidate_count_ > 0 ? 1.0 / candidate_count_ : 1;
  }
  return 1 - (1 - pit) * (1 - wumpus);
}

Location HunterKnowledge::LeastRiskySquare() const {
  Location best(0, 0);
  double best_risk = 2;
  int best_cost = 0;
  const int extent = Extent();
  for (int y = 1; y <= extent; ++y) {
    for (int x = 1; x <= extent; ++x) {
      const Location q(x, y);
      if (At(q).visited || Safe(q)) continue;
      const Plan plan = PlanTo([&q](const Location& from, Orientation) {
        return Adjacent(from, q);
      });
      if (!plan.found) continue;
      const double risk = DeathRisk(q);
      if (risk < best_risk - 1e-9 || (risk < best_risk + 1e-9 && plan.cost < best_cost)) {
        best = q;
        best_risk = risk;
        best_cost = plan.cost;
      }
    }
  }
  return best;
}

Action HunterKnowledge::NextRiskyMove() { return NextStepOnto(LeastRiskySquare()); }

Action HunterKnowledge::NextStepOnto(const Location& target) {
  if (!MayExist(target) || At(target).visited) return NextMoveHome();
  const Plan plan = PlanTo([&target](const Location& q, Orientation o) {
    return Step(q, o) == target;
  });
  if (!plan.found) return NextMoveHome();
  return Do(plan.cost == 0 ? GOFORWARD : plan.first);
}

bool HunterKnowledge::GoldWithinReach() const {
  if (!GoldLocated() || has_gold_) return false;
  return PlanTo([this](const Location& q, Orientation) { return q == gold_; }).found || ShotOpens(true);
}

Action HunterKnowledge::NextGoldMove() {
  const Plan plan = PlanTo([this](const Location& q, Orientation) { return q == gold_; });
  if (plan.found) return Do(plan.first);
  return ShootMove(true);
}

Action HunterKnowledge::Decide() {
  if (glitter_here_ && !has_gold_) return Grab();
  if (has_gold_) return NextMoveHome();
  if (GoldLocated()) {  // seen in an earlier try
    const Plan plan = PlanTo([this](const Location& q, Orientation) { return q == gold_; });
    if (plan.found) return Do(plan.first);
    if (ShotOpens(true)) return ShootMove(true);
  }
  if (SafeUnvisitedReachable()) return NextExploreMove();
  if (ShotWorthIt()) return NextShootMove();
  if (risk_limit_ > 0) {
    const Location target = LeastRiskySquare();
    if (target != Location(0, 0) && DeathRisk(target) <= risk_limit_) return NextRiskyMove();
  }
  return NextMoveHome();
}

}  // namespace hunter
