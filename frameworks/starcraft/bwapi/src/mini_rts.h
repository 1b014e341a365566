// The deterministic mini-RTS behind the BWAPI stand-in: one Terran base, mining, supply, training, building.
#pragma once

#include <cstdarg>
#include <memory>
#include <string>
#include <vector>

#include "BWAPI/Game.h"
#include "BWAPI/Player.h"
#include "BWAPI/Unit.h"

namespace BWAPI {
namespace Standin {

/// What a unit is doing; workers cycle kMoveToMine -> kMining -> kReturnCargo.
enum class Order { kNone, kMoveToMine, kWaitToMine, kMining, kReturnCargo, kMoveToBuild, kConstructing };

/// Game events the host turns into AIModule callbacks, in the order they happened.
struct GameEvent {
  enum class Kind { kDiscover, kShow, kCreate, kComplete, kDestroy };
  Kind kind;
  Unit unit;
};

struct UnitState {
  UnitType type;
  int player = 0;
  double x = 0;  // centre, pixels
  double y = 0;
  int hit_points = 0;
  bool exists = true;
  bool completed = true;
  int resources = 0;
  int initial_resources = 0;
  int remaining_build = 0;  // a building under construction: frames left
  int builder = -1;         // building: the worker constructing it; worker: the building it constructs
  int gatherer = -1;        // resource: the worker harvesting it now
  Order order = Order::kNone;
  int target = -1;      // worker: the resource it harvests
  int carrying = 0;     // 0 nothing, 1 minerals, 2 gas
  int timer = 0;        // frames left of the current harvest
  UnitType build_type;  // worker: what it is about to build
  TilePosition build_tile;
  int last_command_frame = -1;
  std::vector<UnitType> queue;  // producer: the units in training, the first one in progress
  int train_left = 0;
};

struct PlayerState {
  std::string name;
  Race race;
  bool neutral = false;
  int minerals = 0;
  int gas = 0;
  int gathered_minerals = 0;
  int gathered_gas = 0;
  int supply_used = 0;
  TilePosition start;
  Unitset units;
  std::vector<int> dead;  // dead units by type id
};

/// Layout and tuning of a game; the defaults are a one-base Terran start.
struct MiniRtsOptions {
  int map_tiles = 64;
  int start_minerals = 50;
  int start_workers = 4;
  int mineral_fields = 8;
  int minerals_per_field = 1500;
  int gas_per_geyser = 5000;
  int mining_frames = 80;  // frames a worker spends harvesting one load of minerals
  int gas_frames = 37;     // ... of gas
  int load = 8;            // minerals or gas per trip
};

/// The game state and its per-frame update; implements BWAPI::Game for the bot.
class MiniRts : public Game {
 public:
  explicit MiniRts(const MiniRtsOptions& options = MiniRtsOptions());
  ~MiniRts() override;

  /// Advances one frame; events that happened are appended to the event list.
  void Step();
  /// The events since the last TakeEvents call (the initial units' discover/show first).
  std::vector<GameEvent> TakeEvents();
  /// What the bot printed (printf, sendText, Broodwar <<), one entry per call.
  const std::vector<std::string>& text() const { return text_; }

  // Used by UnitInterface and PlayerInterface.
  const UnitState& unit(int id) const { return units_[static_cast<size_t>(id)]; }
  const PlayerState& player_state(int id) const { return players_[static_cast<size_t>(id)]; }
  Unit unit_ptr(int id) const { return id < 0 ? nullptr : unit_handles_[static_cast<size_t>(id)].get(); }
  Player player_ptr(int id) const { return player_handles_[static_cast<size_t>(id)].get(); }
  int SupplyTotal(int player) const;
  int CountUnits(int player, UnitType type, bool completed_only, bool incomplete_only) const;
  bool Gather(int worker, int target);
  bool Train(int producer, UnitType type);
  bool Build(int worker, UnitType type, TilePosition tile);
  bool Stop(int unit);
  bool ReturnCargo(int worker);
  bool CanTrain(int producer, UnitType type) const;
  bool CanGatherFrom(int worker, int target) const;
  bool CanAfford(int player, UnitType type) const;
  bool BuildReserved(TilePosition tile, UnitType type) const;

  // BWAPI::Game
  const Unitset& getAllUnits() const override { return all_units_; }
  const Unitset& getMinerals() const override { return minerals_; }
  const Unitset& getGeysers() const override { return geysers_; }
  const Unitset& getNeutralUnits() const override { return players_[kNeutral].units; }
  const Unitset& getStaticMinerals() const override { return minerals_; }
  const Unitset& getStaticGeysers() const override { return geysers_; }
  Unit getUnit(int unitID) const override;
  int getLatency() const override { return 0; }
  int getFrameCount() const override { return frame_; }
  int getReplayFrameCount() const override { return 0; }
  int getFPS() const override { return 0; }
  double getAverageFPS() const override { return 0; }
  void enableFlag(int) override {}
  Unitset getUnitsInRectangle(int left, int top, int right, int bottom,
                              const UnitFilter& pred = nullptr) const override;
  int mapWidth() const override { return options_.map_tiles; }
  int mapHeight() const override { return options_.map_tiles; }
  std::string mapFileName() const override { return "kse-standin.scm"; }
  std::string mapName() const override { return "kse stand-in"; }
  bool isBuildable(int tileX, int tileY, bool includeBuildings = false) const override;
  bool isVisible(int tileX, int tileY) const override;
  bool isExplored(int tileX, int tileY) const override;
  bool canBuildHere(TilePosition position, UnitType type, Unit builder = nullptr,
                    bool checkExplored = false) override;
  bool canMake(UnitType type, Unit builder = nullptr) const override;
  const TilePosition::list& getStartLocations() const override { return start_locations_; }
  void vPrintf(const char* format, va_list args) override;
  void vSendTextEx(bool toAllies, const char* format, va_list args) override;
  bool isInGame() const override { return true; }
  bool isMultiplayer() const override { return false; }
  bool isPaused() const override { return false; }
  bool isReplay() const override { return false; }
  void setLocalSpeed(int) override {}
  Player self() const override { return player_ptr(kSelf); }
  Player enemy() const override { return nullptr; }
  Player neutral() const override { return player_ptr(kNeutral); }
  int getLatencyFrames() const override { return 0; }
  int getRemainingLatencyFrames() const override { return 0; }
  int elapsedTime() const override { return frame_ * 42 / 1000; }

  static constexpr int kSelf = 0;
  static constexpr int kNeutral = 1;

 private:
  int Spawn(UnitType type, int player, double x, double y, bool completed);
  void Destroy(int id);
  void UpdateWorker(int id);
  void UpdateProducer(int id);
  void UpdateConstruction(int id);
  /// Moves toward the box of unit `to`; true once within reach.
  bool MoveTo(int id, int to);
  bool MoveToPoint(int id, double x, double y);
  int ClosestFreeResource(int worker, bool minerals, int near_unit) const;
  int ClosestDepot(int worker) const;
  void Release(int worker);
  bool TileFree(int tx, int ty, int ignore_unit) const;
  void Emit(GameEvent::Kind kind, int id) { events_.push_back({kind, unit_ptr(id)}); }

  MiniRtsOptions options_;
  int frame_ = 0;
  std::vector<UnitState> units_;
  std::vector<std::unique_ptr<UnitInterface>> unit_handles_;
  std::vector<PlayerState> players_;
  std::vector<std::unique_ptr<PlayerInterface>> player_handles_;
  Unitset all_units_;
  Unitset minerals_;
  Unitset geysers_;
  TilePosition::list start_locations_;
  std::vector<GameEvent> events_;
  std::vector<std::string> text_;
};

/// Distance in pixels from a point to a unit's box (0 inside).
double DistanceToBox(const UnitState& u, double x, double y);

}  // namespace Standin
}  // namespace BWAPI
