// Location.h: a square (X from the left, Y from the bottom, both from 1).
#ifndef LOCATION_H
#define LOCATION_H

class Location {
 public:
  Location();
  Location(int x, int y);
  bool operator==(const Location& other) const;
  bool operator!=(const Location& other) const;

  int X;
  int Y;
};

/// True if the squares share a side (4-neighbourhood); a square is not adjacent to itself.
bool Adjacent(const Location& location1, const Location& location2);

#endif  // LOCATION_H
