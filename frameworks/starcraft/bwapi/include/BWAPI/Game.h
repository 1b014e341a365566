// Stand-in for BWAPI 4.x <BWAPI/Game.h>: the Game interface, BroodwarPtr and the Broodwar wrapper.
#pragma once

#include <cstdarg>
#include <deque>
#include <ostream>
#include <sstream>
#include <string>

#include "BWAPI/Filters.h"
#include "BWAPI/Player.h"
#include "BWAPI/Position.h"
#include "BWAPI/UnitType.h"
#include "BWAPI/Unitset.h"

namespace BWAPI {

/// The game a bot plays; the stand-in's mini-RTS implements it.
class Game {
 public:
  virtual ~Game() = default;

  virtual const Unitset& getAllUnits() const = 0;
  virtual const Unitset& getMinerals() const = 0;
  virtual const Unitset& getGeysers() const = 0;
  virtual const Unitset& getNeutralUnits() const = 0;
  virtual const Unitset& getStaticMinerals() const = 0;
  virtual const Unitset& getStaticGeysers() const = 0;
  virtual Unit getUnit(int unitID) const = 0;
  virtual int getLatency() const = 0;
  virtual int getFrameCount() const = 0;
  virtual int getReplayFrameCount() const = 0;
  virtual int getFPS() const = 0;
  virtual double getAverageFPS() const = 0;
  virtual void enableFlag(int flag) = 0;
  virtual Unitset getUnitsInRectangle(int left, int top, int right, int bottom,
                                      const UnitFilter& pred = nullptr) const = 0;
  virtual int mapWidth() const = 0;
  virtual int mapHeight() const = 0;
  virtual std::string mapFileName() const = 0;
  virtual std::string mapName() const = 0;
  virtual bool isBuildable(int tileX, int tileY, bool includeBuildings = false) const = 0;
  virtual bool isVisible(int tileX, int tileY) const = 0;
  virtual bool isExplored(int tileX, int tileY) const = 0;
  virtual bool canBuildHere(TilePosition position, UnitType type, Unit builder = nullptr,
                            bool checkExplored = false) = 0;
  virtual bool canMake(UnitType type, Unit builder = nullptr) const = 0;
  virtual const TilePosition::list& getStartLocations() const = 0;
  virtual void vPrintf(const char* format, va_list args) = 0;
  virtual void vSendTextEx(bool toAllies, const char* format, va_list args) = 0;
  virtual bool isInGame() const = 0;
  virtual bool isMultiplayer() const = 0;
  virtual bool isPaused() const = 0;
  virtual bool isReplay() const = 0;
  virtual void setLocalSpeed(int speed) = 0;
  virtual Player self() const = 0;
  virtual Player enemy() const = 0;
  virtual Player neutral() const = 0;
  virtual int getLatencyFrames() const = 0;
  virtual int getRemainingLatencyFrames() const = 0;
  virtual int elapsedTime() const = 0;

  bool isBuildable(TilePosition position, bool includeBuildings = false) const;
  bool isVisible(TilePosition position) const;
  bool isExplored(TilePosition position) const;
  Unitset getUnitsOnTile(int tileX, int tileY, const UnitFilter& pred = nullptr) const;
  Unitset getUnitsOnTile(TilePosition tile, const UnitFilter& pred = nullptr) const;
  Unitset getUnitsInRadius(int x, int y, int radius, const UnitFilter& pred = nullptr) const;
  Unitset getUnitsInRadius(Position center, int radius, const UnitFilter& pred = nullptr) const;
  Unit getClosestUnit(Position center, const UnitFilter& pred = nullptr, int radius = 999999) const;
  /// A tile near desiredPosition where type can be built (TilePositions::Invalid if none).
  TilePosition getBuildLocation(UnitType type, TilePosition desiredPosition, int maxRange = 64,
                                bool creep = false) const;
  void printf(const char* format, ...);
  void sendText(const char* format, ...);
  void sendTextEx(bool toAllies, const char* format, ...);
};

/// The game the bot plays; set by the host (or by the module's gameInit export).
extern Game* BroodwarPtr;

/// What BWAPI::Broodwar is: `->` reaches the game, `<<` prints text to it (flushed by std::endl).
class GameWrapper {
 public:
  using ostream_manipulator = std::ostream& (*)(std::ostream&);

  Game* operator->() const;
  template <class T>
  GameWrapper& operator<<(const T& in) {
    ss_ << in;
    return *this;
  }
  GameWrapper& operator<<(ostream_manipulator fn);
  void flush();

 private:
  std::ostringstream ss_;
};

extern GameWrapper Broodwar;

}  // namespace BWAPI
