// Static data of the unit types the stand-in models (values as BWAPI documents them for Brood War).
#include <map>
#include <string>

#include "BWAPI/Race.h"
#include "BWAPI/UnitType.h"

namespace BWAPI {
namespace {

struct TypeData {
  int id;
  const char* name;
  int race;
  int builder;  // whatBuilds().first
  int minerals;
  int gas;
  int build_time;  // frames
  int supply_required;
  int supply_provided;
  int tile_width;
  int tile_height;
  int hit_points;
  double top_speed;  // pixels per frame
  unsigned flags;
};

enum Flag : unsigned {
  kWorker = 1u << 0,
  kBuilding = 1u << 1,
  kDepot = 1u << 2,
  kRefinery = 1u << 3,
  kMineral = 1u << 4,
  kResource = 1u << 5,
  kProducer = 1u << 6,
};

namespace E = UnitTypes::Enum;
constexpr int kT = Races::Enum::Terran;
constexpr int kN = Races::Enum::None;

// clang-format off
constexpr TypeData kTypes[] = {
  // id                          name                       race builder                    min  gas  time  sreq sprov tw th  hp    speed flags
  {E::Terran_Marine,           "Terran_Marine",            kT, E::Terran_Barracks,        50,  0,  360, 2,  0,  1, 1,   40, 4.0,  0},
  {E::Terran_SCV,              "Terran_SCV",               kT, E::Terran_Command_Center,  50,  0,  300, 2,  0,  1, 1,   60, 4.92, kWorker},
  {E::Terran_Command_Center,   "Terran_Command_Center",    kT, E::Terran_SCV,            400,  0, 1800, 0, 20,  4, 3, 1500, 0,    kBuilding | kDepot | kProducer},
  {E::Terran_Supply_Depot,     "Terran_Supply_Depot",      kT, E::Terran_SCV,            100,  0,  600, 0, 16,  3, 2,  500, 0,    kBuilding},
  {E::Terran_Refinery,         "Terran_Refinery",          kT, E::Terran_SCV,            100,  0,  600, 0,  0,  4, 2,  750, 0,    kBuilding | kRefinery | kResource},
  {E::Terran_Barracks,         "Terran_Barracks",          kT, E::Terran_SCV,            150,  0, 1200, 0,  0,  4, 3, 1000, 0,    kBuilding | kProducer},
  {E::Resource_Mineral_Field,  "Resource_Mineral_Field",   kN, E::None,                    1,  0,    1, 0,  0,  2, 1, 100000, 0,  kMineral | kResource},
  {E::Resource_Vespene_Geyser, "Resource_Vespene_Geyser",  kN, E::None,                    1,  0,    1, 0,  0,  4, 2, 100000, 0,  kResource},
};
// clang-format on

const TypeData* Find(int id) {
  for (const TypeData& t : kTypes) {
    if (t.id == id) return &t;
  }
  return nullptr;
}

bool Has(int id, unsigned flag) {
  const TypeData* t = Find(id);
  return t != nullptr && (t->flags & flag) != 0;
}

template <typename F>
int Field(int id, F f) {
  const TypeData* t = Find(id);
  return t == nullptr ? 0 : f(*t);
}

}  // namespace

bool UnitType::isValid() const { return Find(id_) != nullptr || id_ == E::None || id_ == E::AllUnits; }

const std::string& UnitType::getName() const {
  static const std::map<int, std::string> names = [] {
    std::map<int, std::string> m;
    for (const TypeData& t : kTypes) m[t.id] = t.name;
    m[E::None] = "None";
    m[E::AllUnits] = "AllUnits";
    return m;
  }();
  static const std::string unknown = "Unknown";
  auto it = names.find(id_);
  return it == names.end() ? unknown : it->second;
}

Race UnitType::getRace() const { return Race(Find(id_) == nullptr ? Races::Enum::None : Find(id_)->race); }

const std::pair<UnitType, int> UnitType::whatBuilds() const {
  const TypeData* t = Find(id_);
  return {UnitType(t == nullptr ? E::None : t->builder), t == nullptr || t->builder == E::None ? 0 : 1};
}

const std::map<UnitType, int>& UnitType::requiredUnits() const {
  static const std::map<UnitType, int> none;
  static const std::map<UnitType, int> marine = {{UnitTypes::Terran_Barracks, 1}};
  static const std::map<UnitType, int> scv_made = {{UnitTypes::Terran_SCV, 1}};
  static const std::map<UnitType, int> barracks = {{UnitTypes::Terran_SCV, 1}, {UnitTypes::Terran_Command_Center, 1}};
  static const std::map<UnitType, int> scv = {{UnitTypes::Terran_Command_Center, 1}};
  switch (id_) {
    case E::Terran_Marine: return marine;
    case E::Terran_SCV: return scv;
    case E::Terran_Barracks: return barracks;
    case E::Terran_Command_Center:
    case E::Terran_Supply_Depot:
    case E::Terran_Refinery: return scv_made;
    default: return none;
  }
}

int UnitType::mineralPrice() const { return Field(id_, [](const TypeData& t) { return t.minerals; }); }
int UnitType::gasPrice() const { return Field(id_, [](const TypeData& t) { return t.gas; }); }
int UnitType::buildTime() const { return Field(id_, [](const TypeData& t) { return t.build_time; }); }
int UnitType::supplyRequired() const { return Field(id_, [](const TypeData& t) { return t.supply_required; }); }
int UnitType::supplyProvided() const { return Field(id_, [](const TypeData& t) { return t.supply_provided; }); }
int UnitType::tileWidth() const { return Field(id_, [](const TypeData& t) { return t.tile_width; }); }
int UnitType::tileHeight() const { return Field(id_, [](const TypeData& t) { return t.tile_height; }); }
int UnitType::maxHitPoints() const { return Field(id_, [](const TypeData& t) { return t.hit_points; }); }
double UnitType::topSpeed() const {
  const TypeData* t = Find(id_);
  return t == nullptr ? 0 : t->top_speed;
}
bool UnitType::canProduce() const { return Has(id_, kProducer); }
bool UnitType::isResourceContainer() const { return Has(id_, kResource); }
bool UnitType::isResourceDepot() const { return Has(id_, kDepot); }
bool UnitType::isRefinery() const { return Has(id_, kRefinery); }
bool UnitType::isWorker() const { return Has(id_, kWorker); }
bool UnitType::isBuilding() const { return Has(id_, kBuilding); }
bool UnitType::isMineralField() const { return Has(id_, kMineral); }

const UnitType::set& UnitTypes::allUnitTypes() {
  static const UnitType::set all = [] {
    UnitType::set s;
    for (const TypeData& t : kTypes) s.insert(UnitType(t.id));
    return s;
  }();
  return all;
}

const std::string& Race::getName() const {
  static const std::string names[] = {"Zerg", "Terran", "Protoss", "Other", "Unused", "Select", "Random", "None", "Unknown"};
  return names[id_ >= 0 && id_ <= Races::Enum::Unknown ? id_ : Races::Enum::Unknown];
}

UnitType Race::getWorker() const { return id_ == Races::Enum::Terran ? UnitTypes::Terran_SCV : UnitTypes::None; }
UnitType Race::getResourceDepot() const {
  return id_ == Races::Enum::Terran ? UnitTypes::Terran_Command_Center : UnitTypes::None;
}
UnitType Race::getRefinery() const { return id_ == Races::Enum::Terran ? UnitTypes::Terran_Refinery : UnitTypes::None; }
UnitType Race::getSupplyProvider() const {
  return id_ == Races::Enum::Terran ? UnitTypes::Terran_Supply_Depot : UnitTypes::None;
}

}  // namespace BWAPI
