// Stand-in for the base code's worldmodel/worldmodel.h: WorldModel's getters as the base code declares them.
#pragma once

#include "../headers/Field.h"
#include "../headers/headers.h"
#include "../math/vecposition.h"
#include "WorldObject.h"

class WorldModel {
 public:
  WorldModel();
  ~WorldModel();

  WorldObject* getWorldObject(int index);
  VecPosition getMyPosition() const;
  double getMyAngDeg() const;
  double getLastBallSightingTime() const;
  unsigned long getCycle() const;
  int getScoreLeft() const;
  int getScoreRight() const;
  double getTime() const;
  double getGameTime() const;
  int getPlayMode() const;
  int getUNum() const;
  int getSide();
  VecPosition getBall() const;
  VecPosition getTeammate(const int& i) const;
  bool isLocalized() const;
  bool isFallen() const;
  VecPosition g2l(const VecPosition& global) const;
  VecPosition l2g(const VecPosition& local) const;
  double getTeammateLastHeardTime(int index) const;
};
