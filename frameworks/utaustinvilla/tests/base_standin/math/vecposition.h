// Stand-in for the base code's math/vecposition.h: VecPosition with the members the profile and kse_villa use.
#pragma once

#include "../headers/headers.h"

enum CoordSystemT { CARTESIAN = 0, POLAR = 1 };

class VecPosition {
 public:
  VecPosition(double vx = 0, double vy = 0, double vz = 0, CoordSystemT cs = CARTESIAN);

  VecPosition operator-() const;
  VecPosition operator+(const VecPosition& p) const;
  VecPosition operator-(const VecPosition& p) const;
  VecPosition operator*(const double& d) const;

  bool setX(double dX);
  double getX() const;
  bool setY(double dY);
  double getY() const;
  bool setZ(double dZ);
  double getZ() const;

  // Not const in the base code: the profile calls it on a copy.
  double getDistanceTo(const VecPosition p);
  double getMagnitude() const;
  double getTheta() const;
  VecPosition normalize();

 private:
  double m_x;
  double m_y;
  double m_z;
};
