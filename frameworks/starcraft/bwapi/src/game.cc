// Game's non-virtual helpers, BroodwarPtr and the Broodwar wrapper; AIModule's empty callbacks.
#include <climits>
#include <cstdarg>
#include <cstdlib>

#include "BWAPI/AIModule.h"
#include "BWAPI/Game.h"
#include "BWAPI/Unit.h"

namespace BWAPI {

Game* BroodwarPtr = nullptr;
GameWrapper Broodwar;

namespace Standin {
int MapWidthPixels() { return BroodwarPtr == nullptr ? 0 : BroodwarPtr->mapWidth() * 32; }
int MapHeightPixels() { return BroodwarPtr == nullptr ? 0 : BroodwarPtr->mapHeight() * 32; }
}  // namespace Standin

Game* GameWrapper::operator->() const { return BroodwarPtr; }

GameWrapper& GameWrapper::operator<<(ostream_manipulator fn) {
  fn(ss_);
  if (fn == static_cast<ostream_manipulator>(std::endl)) flush();
  return *this;
}

void GameWrapper::flush() {
  std::string text = ss_.str();
  ss_.str(std::string());
  while (!text.empty() && text.back() == '\n') text.pop_back();
  if (!text.empty() && BroodwarPtr != nullptr) BroodwarPtr->printf("%s", text.c_str());
}

bool Game::isBuildable(TilePosition position, bool includeBuildings) const {
  return isBuildable(position.x, position.y, includeBuildings);
}
bool Game::isVisible(TilePosition position) const { return isVisible(position.x, position.y); }
bool Game::isExplored(TilePosition position) const { return isExplored(position.x, position.y); }

Unitset Game::getUnitsOnTile(int tileX, int tileY, const UnitFilter& pred) const {
  Unitset out;
  for (Unit u : getAllUnits()) {
    if (u->getLeft() / 32 > tileX || u->getRight() / 32 < tileX) continue;
    if (u->getTop() / 32 > tileY || u->getBottom() / 32 < tileY) continue;
    if (pred.isValid() && !pred(u)) continue;
    out.insert(u);
  }
  return out;
}

Unitset Game::getUnitsOnTile(TilePosition tile, const UnitFilter& pred) const {
  return getUnitsOnTile(tile.x, tile.y, pred);
}

Unitset Game::getUnitsInRadius(int x, int y, int radius, const UnitFilter& pred) const {
  return getUnitsInRadius(Position(x, y), radius, pred);
}

Unitset Game::getUnitsInRadius(Position center, int radius, const UnitFilter& pred) const {
  Unitset out;
  for (Unit u : getAllUnits()) {
    if (pred.isValid() && !pred(u)) continue;
    if (u->getDistance(center) > radius) continue;
    out.insert(u);
  }
  return out;
}

Unit Game::getClosestUnit(Position center, const UnitFilter& pred, int radius) const {
  Unit best = nullptr;
  int best_d = INT_MAX;
  for (Unit u : getAllUnits()) {
    if (pred.isValid() && !pred(u)) continue;
    const int d = u->getDistance(center);
    if (d > radius || d >= best_d) continue;
    best = u;
    best_d = d;
  }
  return best;
}

namespace {
// Tiles another of our workers is already on its way to build on (the stand-in skips them).
bool Reserved(const Game& game, TilePosition tile, UnitType type) {
  if (game.self() == nullptr) return false;
  for (Unit u : game.self()->getUnits()) {
    const UnitType t = u->getBuildType();
    if (t == UnitTypes::None || !u->getType().isWorker()) continue;
    const Position c = u->getTargetPosition();
    const TilePosition o((c.x - t.tileWidth() * 16) / 32, (c.y - t.tileHeight() * 16) / 32);
    if (tile.x < o.x + t.tileWidth() && o.x < tile.x + type.tileWidth() && tile.y < o.y + t.tileHeight() &&
        o.y < tile.y + type.tileHeight()) {
      return true;
    }
  }
  return false;
}
}  // namespace

TilePosition Game::getBuildLocation(UnitType type, TilePosition desiredPosition, int maxRange, bool) const {
  Game& game = const_cast<Game&>(*this);  // canBuildHere is not const in BWAPI either
  if (type.isRefinery()) {
    Unit best = nullptr;
    for (Unit g : getGeysers()) {
      if (!game.canBuildHere(g->getTilePosition(), type) || Reserved(*this, g->getTilePosition(), type)) continue;
      if (best == nullptr || g->getDistance(Position(desiredPosition)) < best->getDistance(Position(desiredPosition))) {
        best = g;
      }
    }
    return best == nullptr ? TilePositions::Invalid : best->getTilePosition();
  }
  // Rings of growing radius around the desired tile, each scanned row by row: deterministic.
  for (int r = 0; r <= maxRange; ++r) {
    for (int dy = -r; dy <= r; ++dy) {
      for (int dx = -r; dx <= r; ++dx) {
        if (std::abs(dx) != r && std::abs(dy) != r) continue;
        const TilePosition t(desiredPosition.x + dx, desiredPosition.y + dy);
        if (game.canBuildHere(t, type) && !Reserved(*this, t, type)) return t;
      }
    }
  }
  return TilePositions::Invalid;
}

void Game::printf(const char* format, ...) {
  va_list args;
  va_start(args, format);
  vPrintf(format, args);
  va_end(args);
}

void Game::sendText(const char* format, ...) {
  va_list args;
  va_start(args, format);
  vSendTextEx(false, format, args);
  va_end(args);
}

void Game::sendTextEx(bool toAllies, const char* format, ...) {
  va_list args;
  va_start(args, format);
  vSendTextEx(toAllies, format, args);
  va_end(args);
}

AIModule::~AIModule() = default;
void AIModule::onStart() {}
void AIModule::onEnd(bool) {}
void AIModule::onFrame() {}
void AIModule::onSendText(std::string) {}
void AIModule::onReceiveText(Player, std::string) {}
void AIModule::onPlayerLeft(Player) {}
void AIModule::onNukeDetect(Position) {}
void AIModule::onUnitDiscover(Unit) {}
void AIModule::onUnitEvade(Unit) {}
void AIModule::onUnitShow(Unit) {}
void AIModule::onUnitHide(Unit) {}
void AIModule::onUnitCreate(Unit) {}
void AIModule::onUnitDestroy(Unit) {}
void AIModule::onUnitMorph(Unit) {}
void AIModule::onUnitRenegade(Unit) {}
void AIModule::onSaveGame(std::string) {}
void AIModule::onUnitComplete(Unit) {}

}  // namespace BWAPI
