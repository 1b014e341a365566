// Stand-in for BWAPI 4.x <BWAPI/Race.h>: the four races plus None/Unknown (kse test double).
#pragma once

#include <string>

namespace BWAPI {

class UnitType;

namespace Races {
namespace Enum {
enum Enum { Zerg = 0, Terran = 1, Protoss = 2, Random = 6, None = 7, Unknown = 8 };
}  // namespace Enum
}  // namespace Races

/// A race; converts to its id like BWAPI's Type classes.
class Race {
 public:
  constexpr Race(int id = Races::Enum::None) : id_(id) {}  // NOLINT: implicit like BWAPI
  constexpr operator int() const { return id_; }          // NOLINT: implicit like BWAPI
  constexpr int getID() const { return id_; }
  const std::string& getName() const;
  const char* c_str() const { return getName().c_str(); }
  /// The race's worker, resource depot, refinery and supply provider (None where the stand-in lacks it).
  UnitType getWorker() const;
  UnitType getResourceDepot() const;
  UnitType getRefinery() const;
  UnitType getSupplyProvider() const;

 private:
  int id_;
};

namespace Races {
constexpr Race Zerg{Enum::Zerg};
constexpr Race Terran{Enum::Terran};
constexpr Race Protoss{Enum::Protoss};
constexpr Race Random{Enum::Random};
constexpr Race None{Enum::None};
constexpr Race Unknown{Enum::Unknown};
}  // namespace Races

}  // namespace BWAPI
