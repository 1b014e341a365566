// Percept.h: what the agent senses (interface of Holder's Wumpus World Simulator v3.2).
#ifndef PERCEPT_H
#define PERCEPT_H

#include <iosfwd>
#include <vector>

class Percept {
 public:
  Percept();
  Percept(bool stench, bool breeze, bool glitter, bool bump, bool scream);
  void SetPercept(bool stench, bool breeze, bool glitter, bool bump, bool scream);
  /// Writes `[Stench=0,Breeze=0,Glitter=0,Bump=0,Scream=0]` and a newline to std::cout.
  void Print() const;
  /// Writes the same line to `out`.
  void Print(std::ostream& out) const;

  bool Stench;
  bool Breeze;
  bool Glitter;
  bool Bump;
  bool Scream;
};

typedef std::vector<Percept> PerceptList;

#endif  // PERCEPT_H
