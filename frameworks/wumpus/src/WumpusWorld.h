// WumpusWorld.h: one world and the rules of the game (docs/wumpus-rules.md).
#ifndef WUMPUSWORLD_H
#define WUMPUSWORLD_H

#include <iosfwd>
#include <vector>

#include "Action.h"
#include "Percept.h"
#include "WorldState.h"

class WumpusWorld {
 public:
  /// A random size x size world drawn from rand() in the original's order: wumpus, gold, pits.
  explicit WumpusWorld(int size);
  /// A world with the layout of `layout` (size, wumpus, gold, pits); the rest is reset.
  explicit WumpusWorld(const WorldState& layout);

  /// Makes this object the world WumpusWorld(size) would be (the same rand() calls), reusing
  /// its storage: the simulator draws a new world per trial without allocating.
  void Generate(int size);
  /// Makes this object the world WumpusWorld(layout) would be.
  void Load(const WorldState& layout);

  /// Starts a try: agent at (1,1) facing RIGHT with the arrow, wumpus alive, gold in place.
  void Initialize();
  /// The percept of the agent's current situation.
  Percept& GetPercept();
  /// Carries out `action`; call only while !GameOver().
  void ExecuteAction(Action action);
  /// True once the agent is dead or has climbed out.
  bool GameOver() const;
  /// -1 per action, -9 more once the arrow is spent, +1000 out with the gold, -1000 if dead.
  int GetScore() const;
  /// Prints the board, percept, holdings and score to std::cout, as the original does.
  void Print() const;
  /// Prints the same text to `out`.
  void Print(std::ostream& out) const;

  const WorldState& State() const { return currentState; }
  int NumActions() const { return numActions; }
  bool PitAt(const Location& location) const {
    if (!Inside(location)) return false;
    const int n = currentState.worldSize;
    return pitGrid_[static_cast<size_t>((location.Y - 1) * n + (location.X - 1))] != 0;
  }

 private:
  void IndexPits();
  bool Inside(const Location& location) const {
    const int n = currentState.worldSize;
    return location.X >= 1 && location.X <= n && location.Y >= 1 && location.Y <= n;
  }
  bool BreezeAt(const Location& location) const;
  bool StenchAt(const Location& location) const;

  int numActions = 0;
  Percept currentPercept;
  WorldState currentState;
  std::vector<char> pitGrid_;  // worldSize * worldSize, row-major from (1,1)
};

#endif  // WUMPUSWORLD_H
