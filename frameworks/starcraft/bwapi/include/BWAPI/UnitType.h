// Stand-in for BWAPI 4.x <BWAPI/UnitType.h>: the Terran economy units and resources (kse test double).
#pragma once

#include <map>
#include <ostream>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "BWAPI/Race.h"

namespace BWAPI {

namespace UnitTypes {
namespace Enum {
/// The subset of BWAPI's unit type ids the stand-in models; the numbers are BWAPI's.
enum Enum {
  Terran_Marine = 0,
  Terran_SCV = 7,
  Terran_Command_Center = 106,
  Terran_Supply_Depot = 109,
  Terran_Refinery = 110,
  Terran_Barracks = 111,
  Resource_Mineral_Field = 176,
  Resource_Vespene_Geyser = 188,
  None = 228,
  AllUnits = 229,
  Unknown = 233,
};
}  // namespace Enum
}  // namespace UnitTypes

/// A unit type with the static data bots query (costs, build time, supply, size, roles).
class UnitType {
 public:
  using list = std::vector<UnitType>;
  using set = std::set<UnitType>;

  constexpr UnitType(int id = UnitTypes::Enum::None) : id_(id) {}  // NOLINT: implicit like BWAPI
  constexpr operator int() const { return id_; }                  // NOLINT: implicit like BWAPI
  constexpr int getID() const { return id_; }
  bool isValid() const;
  const std::string& getName() const;
  const char* c_str() const { return getName().c_str(); }

  Race getRace() const;
  /// The type that makes this one and how many of it (1 for everything here).
  const std::pair<UnitType, int> whatBuilds() const;
  const std::map<UnitType, int>& requiredUnits() const;
  int mineralPrice() const;
  int gasPrice() const;
  /// Frames to train or construct.
  int buildTime() const;
  /// Supply in BWAPI's doubled units (an SCV needs 2, shown as 1 in game).
  int supplyRequired() const;
  int supplyProvided() const;
  int tileWidth() const;
  int tileHeight() const;
  int width() const { return tileWidth() * 32; }
  int height() const { return tileHeight() * 32; }
  double topSpeed() const;
  int maxHitPoints() const;
  bool canProduce() const;
  bool isResourceContainer() const;
  bool isResourceDepot() const;
  bool isRefinery() const;
  bool isWorker() const;
  bool isBuilding() const;
  bool isAddon() const { return false; }
  bool isMineralField() const;
  bool producesCreep() const { return false; }
  bool requiresPsi() const { return false; }
  bool requiresCreep() const { return false; }

 private:
  int id_;
};

inline std::ostream& operator<<(std::ostream& os, const UnitType& t) { return os << t.getName(); }

namespace UnitTypes {
constexpr UnitType Terran_Marine{Enum::Terran_Marine};
constexpr UnitType Terran_SCV{Enum::Terran_SCV};
constexpr UnitType Terran_Command_Center{Enum::Terran_Command_Center};
constexpr UnitType Terran_Supply_Depot{Enum::Terran_Supply_Depot};
constexpr UnitType Terran_Refinery{Enum::Terran_Refinery};
constexpr UnitType Terran_Barracks{Enum::Terran_Barracks};
constexpr UnitType Resource_Mineral_Field{Enum::Resource_Mineral_Field};
constexpr UnitType Resource_Vespene_Geyser{Enum::Resource_Vespene_Geyser};
constexpr UnitType None{Enum::None};
constexpr UnitType AllUnits{Enum::AllUnits};
constexpr UnitType Unknown{Enum::Unknown};
/// Every type the stand-in knows, in id order.
const UnitType::set& allUnitTypes();
}  // namespace UnitTypes

}  // namespace BWAPI
