// Stand-in for BWAPI 4.x <BWAPI/AIModule.h>: the bot base class and its callbacks (kse test double).
#pragma once

#include <string>

#include "BWAPI/Position.h"

namespace BWAPI {

class UnitInterface;
using Unit = UnitInterface*;
class PlayerInterface;
using Player = PlayerInterface*;

/// A bot: the host calls these callbacks; every default does nothing.
class AIModule {
 public:
  AIModule() = default;
  virtual ~AIModule();
  virtual void onStart();
  virtual void onEnd(bool isWinner);
  virtual void onFrame();
  virtual void onSendText(std::string text);
  virtual void onReceiveText(Player player, std::string text);
  virtual void onPlayerLeft(Player player);
  virtual void onNukeDetect(Position target);
  virtual void onUnitDiscover(Unit unit);
  virtual void onUnitEvade(Unit unit);
  virtual void onUnitShow(Unit unit);
  virtual void onUnitHide(Unit unit);
  virtual void onUnitCreate(Unit unit);
  virtual void onUnitDestroy(Unit unit);
  virtual void onUnitMorph(Unit unit);
  virtual void onUnitRenegade(Unit unit);
  virtual void onSaveGame(std::string gameName);
  virtual void onUnitComplete(Unit unit);
};

}  // namespace BWAPI
