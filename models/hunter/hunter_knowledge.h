// hunter_knowledge.h: what the hunter knows about its cave, and the moves it plans from that.
//
// The hunter's user activity code: a map of visited and provably safe squares built from the
// percepts, the wumpus's possible squares, safe paths (BFS over square and heading), and the
// decisions a statechart's guards and activities need. It assumes nothing the simulator does not
// tell an agent: the world is square, its size is learned from bumps unless given.
//
// Use, once per Process(): Update(percept) first, then one command (each returns the action to
// do and remembers it, so that the next Update knows what happened).
#ifndef HUNTER_KNOWLEDGE_H
#define HUNTER_KNOWLEDGE_H

#include <array>
#include <cstdint>
#include <vector>

#include "Action.h"
#include "Location.h"
#include "Orientation.h"
#include "Percept.h"

namespace hunter {

class HunterKnowledge {
 public:
  /// `world_size` 0: unknown, learned from bumps; otherwise the side of the square world.
  explicit HunterKnowledge(int world_size = 0);

  // --- Lifecycle -------------------------------------------------------------------------
  /// A new try in the same world (Agent::Initialize): back at (1,1) facing RIGHT with the
  /// arrow and no gold, the wumpus alive again; what was learned about the cave is kept.
  void StartTry();
  /// Takes in the percept that followed the last command (call first in every Process()).
  void Update(const Percept& percept);

  // --- Queries for guards ----------------------------------------------------------------
  bool GlitterHere() const { return glitter_here_; }
  bool HasGold() const { return has_gold_; }
  bool HasArrow() const { return has_arrow_; }
  bool AtHome() const { return here_.X == 1 && here_.Y == 1; }
  /// The wumpus is dead (heard its scream in this try).
  bool WumpusDead() const { return wumpus_dead_; }
  /// Exactly one square can hold the wumpus.
  bool WumpusLocated() const;
  /// That square, or (0,0) when not located.
  Location WumpusLocation() const;
  /// The gold's square is known (glitter seen there, in this or an earlier try).
  bool GoldLocated() const { return gold_.X != 0 || gold_.Y != 0; }
  /// That square, or (0,0).
  Location GoldLocation() const { return gold_; }
  /// Some provably safe square not yet visited can be reached over safe squares.
  bool SafeUnvisitedReachable() const;
  /// The arrow is left, the wumpus may be alive, and some shot from a reachable safe square
  /// would turn a pit-free square that only the wumpus makes unsafe into a safe one.
  bool ShotWorthIt() const;
  /// The gold's square is known from an earlier try, the hunter does not hold it, and it can be
  /// reached over safe squares or a shot would open the way (NextGoldMove() then has a move).
  bool GoldWithinReach() const;

  Location Here() const { return here_; }
  Orientation Facing() const { return facing_; }
  /// 0 while unknown.
  int WorldSize() const { return size_; }
  bool Visited(const Location& square) const;
  bool PitFree(const Location& square) const;
  bool WumpusFree(const Location& square) const;
  /// Pit-free and (wumpus dead or wumpus-free): entering it cannot kill.
  bool Safe(const Location& square) const;
  /// The chance that entering `square` kills, from the percepts so far: pits independently with
  /// probability 0.2 given every breeze seen, the wumpus uniformly over its possible squares.
  double DeathRisk(const Location& square) const;
  /// The chance of a pit on `square` alone (the same enumeration; 0.2 where no breeze is about it).
  double PitChance(const Location& square) const;

  /// Keeps the knowledge on the cell grid with the node-by-node search even in worlds that fit
  /// the bitboard (tests compare the two; call before the first Update).
  void UseGridOnly() {
    grid_only_ = true;
    Derive();
  }

  /// A step onto a square not proven safe, weighed against climbing out now.
  struct Risk {
    Location square{0, 0};  // (0,0): no square to step onto
    double death = 1;       // DeathRisk(square)
    int cost = 0;           // actions to step onto it over safe squares
    double gain = 0;        // expected score of the step and what follows, minus that of climbing now
  };
  /// The unproven square next to a reachable safe square whose step has the largest expected gain.
  Risk BestRisk() const;
  /// BestRisk() gains more than climbing out now (the arrow is spent or useless first: see ShotWorthIt).
  bool RiskWorthIt() const;

  // --- Commands for activities (each returns the action to do and records it) ------------
  Action Grab() { return Do(GRAB); }
  Action Climb() { return Do(CLIMB); }
  /// The next step to the nearest safe unvisited square (CLIMB at home if there is none).
  Action NextExploreMove();
  /// The next step home over safe squares; CLIMB once there.
  Action NextMoveHome();
  /// The next step of the cheapest worthwhile shot: walk, turn, then SHOOT.
  Action NextShootMove();
  /// The next step towards `target` over safe squares (CLIMB at home if it cannot be reached).
  Action NextMoveTowards(const Location& target);
  /// The next step to the known gold over safe squares, or of the shot that opens the way.
  Action NextGoldMove();
  /// The next step onto BestRisk().square: over safe squares to it, then into it.
  Action NextRiskyMove();
  /// The next step onto `target`: over safe squares to a neighbour of it, then into it.
  Action NextStepOnto(const Location& target);
  /// Records an action chosen elsewhere.
  Action Do(Action action);

  struct Cave;  // a cave drawn from the posterior (hunter_risk.cc)

 private:
  struct Cell {
    bool visited = false;
    bool breeze = false;
    bool stench = false;
    bool wumpus_free_seen = false;  // visited while the wumpus was alive: it is not here
  };
  struct Shot {
    Location from;
    Orientation facing;
    bool scream;
  };
  struct Plan {
    bool found = false;
    Action first = CLIMB;
    int cost = 0;
  };
  struct Node {
    Location square;
    Orientation facing;
    Action first;
    int cost;
  };
  // A set of squares of an 8 x 8 board, bit y * 8 + x (coordinates 0..7: the squares 1..6 of
  // worlds up to 6 x 6 and their border). Per orientation: Masks[o].
  using Mask = std::uint64_t;
  using Masks = std::array<Mask, 4>;

  int Extent() const;  // largest coordinate that may exist
  bool MayExist(const Location& square) const;
  const Cell& At(const Location& square) const;
  Cell& At(const Location& square);
  bool VisitedAt(const Location& square) const;  // `square` may exist
  bool BreezeAt(const Location& square) const;   // `square` may exist
  void Grow(int coordinate);
  void Derive();      // the derived facts, by the board or by the grid
  void Recompute();   // the grid's derived facts (worlds beyond the board)
  void DeriveBoard(); // the board's derived facts
  void DeriveSafe();
  bool OnRay(const Shot& shot, const Location& square) const;
  // Pit-free, unvisited (unless `visited_too`), and only the wumpus in doubt.
  bool Blocked(const Location& square, bool visited_too) const;
  // Cheapest action sequence from (here, facing) to a state accepted by `goal` (any world).
  template <typename Goal>
  Plan PlanTo(const Goal& goal) const;
  bool ShotUnlocks(const Location& from, Orientation facing, bool visited_too) const;
  bool ShotOpens(bool visited_too) const;
  Action ShootMove(bool visited_too);
  // The board's versions (fast_ and here_ safe): the same answers as PlanTo and the loops.
  bool BoardReady() const;
  Mask Reachable() const;  // the safe squares connected to here_
  // BoardPlan's first layers for one goal and safe set, kept for the next plan to the same goal
  // (small: the blackboard holding the knowledge is zeroed for every world).
  static constexpr int kCachedLayers = 12;
  struct PlanCache {
    Masks goal;
    Mask safe = 0;
    int count = 0;  // 0: empty
    bool complete = false;
    std::array<Masks, kCachedLayers> layers;
  };
  // The facts DeriveBoard() worked from.
  struct BoardFacts {
    Mask visited, breeze, stench, wumpus_free_seen, shot_rays;
    int extent, size;
    bool operator==(const BoardFacts& o) const {
      return visited == o.visited && breeze == o.breeze && stench == o.stench &&
             wumpus_free_seen == o.wumpus_free_seen && shot_rays == o.shot_rays &&
             extent == o.extent && size == o.size;
    }
  };
  Plan BoardPlan(const Masks& goal, PlanCache* cache) const;
  Plan BoardPlanToSquares(Mask goal, PlanCache* cache) const;
  Mask BlockedMask(bool visited_too) const;
  Mask ShootersMask(bool visited_too) const;
  Action BoardShootMove(bool visited_too);
  Plan PlanHome() const;
  Plan PlanStepOnto(const Location& target) const;  // to a neighbour of target, facing it
  Plan PlanExplore() const;
  Plan PlanGold() const;

  // hunter_risk.cc: the risk of the facts below, evaluated once per try (the walk to the square
  // changes none of them).
  struct RiskKey {
    Mask visited, breeze, stench, wumpus_free_seen, shot_rays;
    int size, known_extent;
    bool arrow, gold, wumpus_dead;
    bool operator==(const RiskKey& o) const {
      return visited == o.visited && breeze == o.breeze && stench == o.stench &&
             wumpus_free_seen == o.wumpus_free_seen && shot_rays == o.shot_rays && size == o.size &&
             known_extent == o.known_extent && arrow == o.arrow && gold == o.gold &&
             wumpus_dead == o.wumpus_dead;
    }
  };
  Risk EvaluateRisk() const;
  double Rollout(const Cave& cave, const Location& target) const;
  Action SafeMove();  // the rollouts' continuation: the statechart's branches without takeRisk
  mutable bool risk_cached_ = false;
  mutable RiskKey risk_key_{};
  mutable Risk risk_;

  int size_;           // 0: unknown
  int known_extent_;   // the largest coordinate visited: squares up to it exist
  int cap_;            // side of the cell grid
  // The facts as squares of the board (kept while here_ is on it: coordinates up to 7).
  Mask visited_ = 0;
  Mask breeze_ = 0;
  Mask stench_ = 0;
  Mask wumpus_free_seen_ = 0;
  Mask shot_rays_ = ~Mask{0};  // where every shot so far allows the wumpus
  // Derived by DeriveBoard(): used while fast_ (the whole world fits the board).
  bool grid_only_ = false;
  bool fast_ = true;
  Mask exist_ = 0;
  Mask pit_free_mask_ = 0;
  Mask candidates_ = 0;
  Mask safe_ = 0;
  BoardFacts derived_from_{0, 0, 0, 0, 0, -1, -1};
  mutable PlanCache home_plans_;
  mutable PlanCache explore_plans_;
  mutable Mask reach_key_ = 0;  // safe_ when reach_ was computed (0: never)
  mutable Mask reach_ = 0;
  // The grid, for worlds beyond the board (empty until then).
  std::vector<Cell> cells_;
  std::vector<Shot> shots_;
  // Derived by Recompute() from the grid (used while !fast_).
  std::vector<char> pit_free_;
  std::vector<char> wumpus_candidate_;
  std::vector<Location> visited_list_;
  mutable std::vector<char> seen_;
  mutable std::vector<Node> queue_;
  bool wumpus_open_ = true;  // candidates may lie beyond what we can enumerate
  int candidate_count_ = 0;
  Location candidate_;

  Location gold_{0, 0};
  Location here_;
  Orientation facing_ = RIGHT;
  bool has_arrow_ = true;
  bool has_gold_ = false;
  bool wumpus_dead_ = false;
  bool glitter_here_ = false;
  bool pending_ = false;
  Action last_ = CLIMB;
};

}  // namespace hunter

#endif  // HUNTER_KNOWLEDGE_H
