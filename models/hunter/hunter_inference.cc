// hunter_inference.cc: what the percepts prove (pit-free, wumpus candidates, safe squares) and
// the exact chance of death on a square they do not prove safe.
#include "hunter_knowledge.h"

#include <algorithm>
#include <vector>

#include "hunter_board.h"

namespace hunter {

using board::Mask;
using board::kBoardSide;
using board::kBoardExtent;
using board::Step;
using board::Near;
using board::Bit;
using board::kHome;
using board::kExist;
using board::Neighbours;
using board::NearMask;
using board::Count;

bool HunterKnowledge::OnRay(const Shot& shot, const Location& square) const {
  switch (shot.facing) {
    case RIGHT: return square.Y == shot.from.Y && square.X > shot.from.X;
    case UP: return square.X == shot.from.X && square.Y > shot.from.Y;
    case LEFT: return square.Y == shot.from.Y && square.X < shot.from.X;
    case DOWN: return square.X == shot.from.X && square.Y < shot.from.Y;
  }
  return false;
}

void HunterKnowledge::Derive() {
  fast_ = !grid_only_ && Extent() <= kBoardExtent;
  if (fast_) {
    DeriveBoard();
  } else {
    derived_from_.extent = -1;  // Recompute() overwrites what the board derived
    Grow(std::max(known_extent_, size_));
    Recompute();
  }
}

// The same inference as Recompute(), on the board: pit-free = visited, (1,1), or next to a
// visited square without breeze; the wumpus's candidates = next to (or on) every square that
// stank, next to none that did not, not where we stood while it lived, and as the shots allow.
void HunterKnowledge::DeriveBoard() {
  const BoardFacts facts{visited_, breeze_, stench_, wumpus_free_seen_,
                         shot_rays_, Extent(), size_};
  if (facts == derived_from_) {  // a turn, or a square seen before: nothing new
    DeriveSafe();
    return;
  }
  derived_from_ = facts;
  exist_ = kExist[Extent()];
  const Mask visited = visited_ & exist_;
  pit_free_mask_ = (visited | kHome | Neighbours(visited & ~breeze_)) & exist_;
  Mask near_every_stench = ~Mask{0};
  for (Mask stinking = visited & stench_; stinking != 0; stinking &= stinking - 1) {
    near_every_stench &= NearMask(stinking & (~stinking + 1));
  }
  candidates_ = exist_ & ~kHome & ~wumpus_free_seen_ & near_every_stench &
                ~NearMask(visited & ~stench_) & shot_rays_;
  candidate_count_ = Count(candidates_);
  candidate_ = Location();
  if (candidates_ != 0) {
    const int last = 63 - __builtin_clzll(candidates_);  // the last in row-major order
    candidate_ = Location(last % kBoardSide, last / kBoardSide);
  }
  // With the size unknown and no stench yet, the wumpus may be beyond what we enumerate.
  wumpus_open_ = size_ == 0 && (visited & stench_) == 0;
  DeriveSafe();
}

void HunterKnowledge::DeriveSafe() {
  safe_ = pit_free_mask_ & (wumpus_dead_ ? ~Mask{0} : ~candidates_);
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
  std::vector<Location>& visited = visited_list_;
  visited.clear();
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
  return MayExist(square) && VisitedAt(square);
}

bool HunterKnowledge::PitFree(const Location& square) const {
  if (!MayExist(square)) return false;
  if (fast_) return (pit_free_mask_ & Bit(square)) != 0;
  return pit_free_[static_cast<size_t>(square.Y * cap_ + square.X)] != 0;
}

bool HunterKnowledge::WumpusFree(const Location& square) const {
  if (!MayExist(square)) return true;
  if (fast_) return (candidates_ & Bit(square)) == 0;
  return wumpus_candidate_[static_cast<size_t>(square.Y * cap_ + square.X)] == 0;
}

bool HunterKnowledge::Safe(const Location& square) const {
  return PitFree(square) && (wumpus_dead_ || WumpusFree(square));
}

// With `visited_too`, a square visited in an earlier try counts as well: the wumpus lives again
// in every try, so the square where it died is closed until it is shot again (worth it on the
// way to a gold seen before).
bool HunterKnowledge::Blocked(const Location& square, bool visited_too) const {
  return MayExist(square) && (visited_too || !VisitedAt(square)) && PitFree(square) &&
         !WumpusFree(square);
}

// Exact posterior over the unproven squares next to visited ones (the only squares a breeze
// seen can be about), enumerated; too many such squares (> 20) count as certain death.
double HunterKnowledge::DeathRisk(const Location& square) const {
  if (!MayExist(square)) return 0;
  if (Visited(square) || Safe(square)) return 0;
  const double pit = PitChance(square);
  double wumpus = 0;
  if (!wumpus_dead_ && !WumpusFree(square)) {
    wumpus = candidate_count_ > 0 ? 1.0 / candidate_count_ : 1;
  }
  return 1 - (1 - pit) * (1 - wumpus);
}

double HunterKnowledge::PitChance(const Location& square) const {
  if (!MayExist(square) || Visited(square) || PitFree(square)) return 0;
  std::vector<Location> frontier;
  const int extent = Extent();
  for (int y = 1; y <= extent; ++y) {
    for (int x = 1; x <= extent; ++x) {
      const Location q(x, y);
      if (VisitedAt(q) || PitFree(q)) continue;
      bool next_to_visited = false;
      for (int o = 0; o < 4; ++o) {
        const Location v = Step(q, static_cast<Orientation>(o));
        if (MayExist(v) && VisitedAt(v)) next_to_visited = true;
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
        if (VisitedAt(v) && BreezeAt(v)) breezy.push_back(v);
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
    pit = total > 0 ? with_pit / total : 1;
  }
  return pit;
}

}  // namespace hunter
