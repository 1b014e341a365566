// Percept.cc: construction and printing of percepts.
#include "Percept.h"

#include <iostream>

Percept::Percept() : Percept(false, false, false, false, false) {}

Percept::Percept(bool stench, bool breeze, bool glitter, bool bump, bool scream)
    : Stench(stench), Breeze(breeze), Glitter(glitter), Bump(bump), Scream(scream) {}

void Percept::SetPercept(bool stench, bool breeze, bool glitter, bool bump, bool scream) {
  Stench = stench;
  Breeze = breeze;
  Glitter = glitter;
  Bump = bump;
  Scream = scream;
}

void Percept::Print() const { Print(std::cout); }

void Percept::Print(std::ostream& out) const {
  out << "[Stench=" << (Stench ? 1 : 0) << ",Breeze=" << (Breeze ? 1 : 0)
      << ",Glitter=" << (Glitter ? 1 : 0) << ",Bump=" << (Bump ? 1 : 0)
      << ",Scream=" << (Scream ? 1 : 0) << "]\n";
}
