// hunter_knowledge.cc: the percepts taken in, what each command did, and the facts' storage.
//
// Two representations of the same knowledge. Worlds up to 6 x 6 (every world of the default
// size 4) live on an 8 x 8 bitboard (hunter_board.h): each fact is a 64-bit mask, the inference is
// a handful of shifts per percept, the searches are breadth-first layers of masks, and nothing is
// allocated. Larger worlds use the cell grid and the node-by-node search. Both give the same
// answers (the grid's code is the definition; hunter_knowledge_test checks the board against it).
// The inference is in hunter_inference.cc, the paths and moves in hunter_planning.cc, the value
// of a risky step in hunter_risk.cc.
#include "hunter_knowledge.h"

#include <algorithm>
#include <vector>

#include "hunter_board.h"

namespace hunter {

using board::Mask;
using board::kBoardSide;
using board::kBoardExtent;
using board::Step;
using board::OnBoard;
using board::Bit;
using board::RayMask;

HunterKnowledge::HunterKnowledge(int world_size)
    : size_(world_size > 0 ? world_size : 0),
      known_extent_(1),
      cap_(std::max(world_size, 6) + 2) {
  shots_.reserve(4);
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
  risk_cached_ = false;
  Derive();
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
          if (!wumpus_dead_) {
            const Shot shot{here_, facing_, percept.Scream};
            shots_.push_back(shot);
            const Mask ray = RayMask(shot.from, shot.facing);
            shot_rays_ &= shot.scream ? ray : ~ray;
          }
          if (percept.Scream) wumpus_dead_ = true;
        }
        break;
      case CLIMB: break;
    }
    pending_ = false;
  }
  known_extent_ = std::max({known_extent_, here_.X, here_.Y});
  if (OnBoard(here_)) {
    const Mask bit = Bit(here_);
    visited_ |= bit;
    breeze_ = percept.Breeze ? breeze_ | bit : breeze_ & ~bit;
    stench_ = percept.Stench ? stench_ | bit : stench_ & ~bit;
    if (!wumpus_dead_) wumpus_free_seen_ |= bit;  // alive here, so no live wumpus here
  }
  if (!cells_.empty() || !fast_ || Extent() > kBoardExtent) {
    Grow(std::max(known_extent_, size_));
    Cell& cell = At(here_);
    cell.visited = true;
    cell.breeze = percept.Breeze;
    cell.stench = percept.Stench;
    if (!wumpus_dead_) cell.wumpus_free_seen = true;
  }
  glitter_here_ = percept.Glitter;
  if (percept.Glitter) gold_ = here_;  // it is back there in every later try
  Derive();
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

bool HunterKnowledge::BreezeAt(const Location& square) const {
  return fast_ ? (breeze_ & Bit(square)) != 0 : At(square).breeze;
}

bool HunterKnowledge::VisitedAt(const Location& square) const {
  return fast_ ? (visited_ & Bit(square)) != 0 : At(square).visited;
}

// Keeps every square up to `coordinate` + 1 (and its neighbours) inside the grid. The first
// call makes the grid from the board (every square visited so far is on it).
void HunterKnowledge::Grow(int coordinate) {
  if (cells_.empty()) {
    cells_.assign(static_cast<size_t>(cap_) * static_cast<size_t>(cap_), Cell());
    for (int y = 1; y < kBoardSide && y < cap_; ++y) {
      for (int x = 1; x < kBoardSide && x < cap_; ++x) {
        const Mask bit = Bit(x, y);
        Cell& cell = At(Location(x, y));
        cell.visited = (visited_ & bit) != 0;
        cell.breeze = (breeze_ & bit) != 0;
        cell.stench = (stench_ & bit) != 0;
        cell.wumpus_free_seen = (wumpus_free_seen_ & bit) != 0;
      }
    }
  }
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

}  // namespace hunter
