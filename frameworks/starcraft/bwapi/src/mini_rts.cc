// The mini-RTS update: harvesting trips, construction, training, supply, events; deterministic by unit id.
#include "mini_rts.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

namespace BWAPI {
namespace Standin {
namespace {

constexpr double kReach = 12;        // pixels from a target's box that count as "arrived"
constexpr double kNearbyField = 192;  // a waiting worker switches to a free field this close to its own
constexpr int kMaxSupply = 400;
constexpr int kQueueLimit = 5;

double DistanceToRect(double left, double top, double right, double bottom, double x, double y) {
  const double dx = x < left ? left - x : (x > right ? x - right : 0);
  const double dy = y < top ? top - y : (y > bottom ? y - bottom : 0);
  return std::sqrt(dx * dx + dy * dy);
}

double HalfWidth(UnitType t) { return t.tileWidth() * 16.0; }
double HalfHeight(UnitType t) { return t.tileHeight() * 16.0; }

}  // namespace

double DistanceToBox(const UnitState& u, double x, double y) {
  return DistanceToRect(u.x - HalfWidth(u.type), u.y - HalfHeight(u.type), u.x + HalfWidth(u.type),
                        u.y + HalfHeight(u.type), x, y);
}

MiniRts::MiniRts(const MiniRtsOptions& options) : options_(options) {
  players_.resize(2);
  players_[kSelf].name = "kse";
  players_[kSelf].race = Races::Terran;
  players_[kSelf].minerals = options_.start_minerals;
  players_[kNeutral].name = "Neutral";
  players_[kNeutral].race = Races::None;
  players_[kNeutral].neutral = true;
  for (int i = 0; i < 2; ++i) {
    players_[static_cast<size_t>(i)].dead.assign(UnitTypes::Enum::Unknown + 1, 0);
    player_handles_.push_back(std::make_unique<PlayerInterface>(this, i));
  }
  // One base: the command center in the middle, a mineral line to its west, a geyser to its north.
  const TilePosition cc_tile(options_.map_tiles / 2 - 2, options_.map_tiles / 2 - 2);
  players_[kSelf].start = cc_tile;
  start_locations_.push_back(cc_tile);
  const double cc_x = cc_tile.x * 32 + 64;
  const double cc_y = cc_tile.y * 32 + 48;
  Spawn(UnitTypes::Terran_Command_Center, kSelf, cc_x, cc_y, true);
  for (int i = 0; i < options_.mineral_fields; ++i) {
    const int tx = cc_tile.x - 5 - (i % 2);
    const int ty = cc_tile.y - 3 + i;
    const int id = Spawn(UnitTypes::Resource_Mineral_Field, kNeutral, tx * 32 + 32, ty * 32 + 16, true);
    units_[static_cast<size_t>(id)].resources = units_[static_cast<size_t>(id)].initial_resources =
        options_.minerals_per_field;
  }
  const int geyser = Spawn(UnitTypes::Resource_Vespene_Geyser, kNeutral, cc_tile.x * 32 + 64 + 32,
                           (cc_tile.y - 5) * 32 + 32, true);
  units_[static_cast<size_t>(geyser)].resources = units_[static_cast<size_t>(geyser)].initial_resources =
      options_.gas_per_geyser;
  for (int i = 0; i < options_.start_workers; ++i) {
    Spawn(UnitTypes::Terran_SCV, kSelf, cc_x - 48 + 24 * (i % 5), cc_y + 60 + 24 * (i / 5), true);
    players_[kSelf].supply_used += UnitTypes::Terran_SCV.supplyRequired();
  }
  for (size_t i = 0; i < units_.size(); ++i) {
    Emit(GameEvent::Kind::kDiscover, static_cast<int>(i));
    Emit(GameEvent::Kind::kShow, static_cast<int>(i));
  }
}

MiniRts::~MiniRts() = default;

int MiniRts::Spawn(UnitType type, int player, double x, double y, bool completed) {
  const int id = static_cast<int>(units_.size());
  UnitState u;
  u.type = type;
  u.player = player;
  u.x = x;
  u.y = y;
  u.completed = completed;
  u.hit_points = completed ? type.maxHitPoints() : std::max(1, type.maxHitPoints() / 10);
  units_.push_back(u);
  unit_handles_.push_back(std::make_unique<UnitInterface>(this, id));
  Unit handle = unit_handles_.back().get();
  all_units_.insert(handle);
  players_[static_cast<size_t>(player)].units.insert(handle);
  if (type.isMineralField()) minerals_.insert(handle);
  if (type == UnitTypes::Resource_Vespene_Geyser) geysers_.insert(handle);
  return id;
}

void MiniRts::Destroy(int id) {
  UnitState& u = units_[static_cast<size_t>(id)];
  if (!u.exists) return;
  if (u.type.isWorker()) Release(id);
  u.exists = false;
  u.hit_points = 0;
  Unit handle = unit_ptr(id);
  all_units_.erase(handle);
  minerals_.erase(handle);
  geysers_.erase(handle);
  PlayerState& p = players_[static_cast<size_t>(u.player)];
  p.units.erase(handle);
  p.supply_used -= u.type.supplyRequired();
  ++p.dead[static_cast<size_t>(u.type.getID())];
  Emit(GameEvent::Kind::kDestroy, id);
}

std::vector<GameEvent> MiniRts::TakeEvents() {
  std::vector<GameEvent> out;
  out.swap(events_);
  return out;
}

void MiniRts::Step() {
  ++frame_;
  const size_t n = units_.size();  // units made this frame first act on the next one
  for (size_t i = 0; i < n; ++i) {
    const UnitState& u = units_[i];
    if (!u.exists) continue;
    const int id = static_cast<int>(i);
    if (u.type.isWorker()) {
      UpdateWorker(id);
    } else if (u.type.isBuilding() && !u.completed) {
      UpdateConstruction(id);
    } else if (u.type.canProduce()) {
      UpdateProducer(id);
    }
  }
}

bool MiniRts::MoveToPoint(int id, double x, double y) {
  UnitState& u = units_[static_cast<size_t>(id)];
  const double dx = x - u.x;
  const double dy = y - u.y;
  const double len = std::sqrt(dx * dx + dy * dy);
  const double speed = u.type.topSpeed();
  if (len <= speed) {
    u.x = x;
    u.y = y;
    return true;
  }
  u.x += dx / len * speed;
  u.y += dy / len * speed;
  return false;
}

bool MiniRts::MoveTo(int id, int to) {
  const UnitState& t = units_[static_cast<size_t>(to)];
  UnitState& u = units_[static_cast<size_t>(id)];
  if (DistanceToBox(t, u.x, u.y) <= kReach) return true;
  MoveToPoint(id, t.x, t.y);
  return DistanceToBox(t, u.x, u.y) <= kReach;
}

void MiniRts::Release(int worker) {
  UnitState& w = units_[static_cast<size_t>(worker)];
  if (w.target >= 0 && units_[static_cast<size_t>(w.target)].gatherer == worker) {
    units_[static_cast<size_t>(w.target)].gatherer = -1;
  }
  w.timer = 0;
}

int MiniRts::ClosestFreeResource(int worker, bool only_free, int near_unit) const {
  const UnitState& w = units_[static_cast<size_t>(worker)];
  int best = -1;
  double best_d = std::numeric_limits<double>::max();
  for (Unit m : minerals_) {
    const UnitState& f = units_[static_cast<size_t>(m->getID())];
    if (only_free && f.gatherer != -1) continue;
    if (near_unit >= 0) {
      const UnitState& n = units_[static_cast<size_t>(near_unit)];
      if (std::hypot(f.x - n.x, f.y - n.y) > kNearbyField) continue;
    }
    const double d = DistanceToBox(f, w.x, w.y);
    if (d < best_d) {
      best_d = d;
      best = m->getID();
    }
  }
  return best;
}

int MiniRts::ClosestDepot(int worker) const {
  const UnitState& w = units_[static_cast<size_t>(worker)];
  int best = -1;
  double best_d = std::numeric_limits<double>::max();
  for (Unit d : players_[static_cast<size_t>(w.player)].units) {
    const UnitState& u = units_[static_cast<size_t>(d->getID())];
    if (!u.type.isResourceDepot() || !u.completed) continue;
    const double dist = DistanceToBox(u, w.x, w.y);
    if (dist < best_d) {
      best_d = dist;
      best = d->getID();
    }
  }
  return best;
}

void MiniRts::UpdateWorker(int id) {
  UnitState& w = units_[static_cast<size_t>(id)];
  switch (w.order) {
    case Order::kNone:
    case Order::kConstructing:
      return;
    case Order::kMoveToMine:
    case Order::kWaitToMine: {
      if (w.target < 0 || !units_[static_cast<size_t>(w.target)].exists) {
        const bool was_mineral = w.target < 0 || units_[static_cast<size_t>(w.target)].type.isMineralField();
        w.target = was_mineral ? ClosestFreeResource(id, false, -1) : -1;
        w.order = w.target < 0 ? Order::kNone : Order::kMoveToMine;
        return;
      }
      if (w.order == Order::kMoveToMine && !MoveTo(id, w.target)) return;
      UnitState& r = units_[static_cast<size_t>(w.target)];
      if (r.gatherer == -1) {
        r.gatherer = id;
        w.order = Order::kMining;
        w.timer = r.type.isMineralField() ? options_.mining_frames : options_.gas_frames;
        return;
      }
      const int alt = r.type.isMineralField() ? ClosestFreeResource(id, true, w.target) : -1;
      if (alt >= 0) {
        w.target = alt;
        w.order = Order::kMoveToMine;
      } else {
        w.order = Order::kWaitToMine;
      }
      return;
    }
    case Order::kMining: {
      if (--w.timer > 0) return;
      UnitState& r = units_[static_cast<size_t>(w.target)];
      const int amount = std::min(options_.load, r.resources);
      r.resources -= amount;
      r.gatherer = -1;
      w.carrying = r.type.isMineralField() ? 1 : 2;
      w.timer = amount;  // the load, until delivered
      w.order = Order::kReturnCargo;
      if (r.resources == 0 && r.type.isMineralField()) Destroy(w.target);
      return;
    }
    case Order::kReturnCargo: {
      const int depot = ClosestDepot(id);
      if (depot < 0) {
        w.order = Order::kNone;
        return;
      }
      if (!MoveTo(id, depot)) return;
      PlayerState& p = players_[static_cast<size_t>(w.player)];
      if (w.carrying == 1) {
        p.minerals += w.timer;
        p.gathered_minerals += w.timer;
      } else if (w.carrying == 2) {
        p.gas += w.timer;
        p.gathered_gas += w.timer;
      }
      const bool was_minerals = w.carrying != 2;
      w.carrying = 0;
      w.timer = 0;
      if (w.target >= 0 && units_[static_cast<size_t>(w.target)].exists) {
        w.order = Order::kMoveToMine;
      } else {
        w.target = was_minerals ? ClosestFreeResource(id, false, -1) : -1;
        w.order = w.target < 0 ? Order::kNone : Order::kMoveToMine;
      }
      return;
    }
    case Order::kMoveToBuild: {
      const UnitType t = w.build_type;
      const double cx = w.build_tile.x * 32 + HalfWidth(t);
      const double cy = w.build_tile.y * 32 + HalfHeight(t);
      const double left = w.build_tile.x * 32;
      const double top = w.build_tile.y * 32;
      if (DistanceToRect(left, top, left + 2 * HalfWidth(t), top + 2 * HalfHeight(t), w.x, w.y) > kReach) {
        MoveToPoint(id, cx, cy);
        return;
      }
      if (!canBuildHere(w.build_tile, t, unit_ptr(id)) || !CanAfford(w.player, t)) {
        w.order = Order::kNone;  // as in the game: the worker gives up and stands idle
        w.build_type = UnitTypes::None;
        return;
      }
      PlayerState& p = players_[static_cast<size_t>(w.player)];
      p.minerals -= t.mineralPrice();
      p.gas -= t.gasPrice();
      const int player = w.player;
      const int b = Spawn(t, player, cx, cy, false);
      UnitState& built = units_[static_cast<size_t>(b)];
      UnitState& worker = units_[static_cast<size_t>(id)];  // Spawn may have moved units_
      built.remaining_build = t.buildTime();
      built.builder = id;
      if (t.isRefinery()) {
        for (Unit g : geysers_) {
          if (g->getTilePosition() == worker.build_tile) built.resources = built.initial_resources = g->getResources();
        }
      }
      worker.builder = b;
      worker.order = Order::kConstructing;
      Emit(GameEvent::Kind::kCreate, b);
      return;
    }
  }
}

void MiniRts::UpdateConstruction(int id) {
  UnitState& b = units_[static_cast<size_t>(id)];
  if (--b.remaining_build > 0) {
    b.hit_points = std::max(b.hit_points, b.type.maxHitPoints() * (b.type.buildTime() - b.remaining_build) /
                                              std::max(1, b.type.buildTime()));
    return;
  }
  b.remaining_build = 0;
  b.completed = true;
  b.hit_points = b.type.maxHitPoints();
  if (b.builder >= 0) {
    UnitState& w = units_[static_cast<size_t>(b.builder)];
    w.order = Order::kNone;
    w.builder = -1;
    w.build_type = UnitTypes::None;
    w.target = -1;
    b.builder = -1;
  }
  Emit(GameEvent::Kind::kComplete, id);
}

void MiniRts::UpdateProducer(int id) {
  UnitState& p = units_[static_cast<size_t>(id)];
  if (!p.completed || p.queue.empty() || --p.train_left > 0) return;
  const UnitType t = p.queue.front();
  p.queue.erase(p.queue.begin());
  p.train_left = p.queue.empty() ? 0 : p.queue.front().buildTime();
  // New units appear below the producer, spread along a row so they are easy to tell apart.
  const int n = static_cast<int>(units_.size());
  const double x = p.x - 48 + 24 * (n % 5);
  const double y = p.y + HalfHeight(p.type) + 12 + 24 * ((n / 5) % 2);
  const int player = p.player;
  const int u = Spawn(t, player, x, y, true);
  Emit(GameEvent::Kind::kCreate, u);
  Emit(GameEvent::Kind::kComplete, u);
}

int MiniRts::SupplyTotal(int player) const {
  int total = 0;
  for (Unit u : players_[static_cast<size_t>(player)].units) {
    const UnitState& s = units_[static_cast<size_t>(u->getID())];
    if (s.completed) total += s.type.supplyProvided();
  }
  return std::min(total, kMaxSupply);
}

int MiniRts::CountUnits(int player, UnitType type, bool completed_only, bool incomplete_only) const {
  int n = 0;
  const bool any = type == UnitTypes::AllUnits;
  for (Unit u : players_[static_cast<size_t>(player)].units) {
    const UnitState& s = units_[static_cast<size_t>(u->getID())];
    if (!any && s.type != type) continue;
    if (completed_only && !s.completed) continue;
    if (incomplete_only && s.completed) continue;
    ++n;
  }
  if (completed_only) return n;
  for (Unit u : players_[static_cast<size_t>(player)].units) {
    for (UnitType q : units_[static_cast<size_t>(u->getID())].queue) {
      if (any || q == type) ++n;
    }
  }
  return n;
}

bool MiniRts::CanAfford(int player, UnitType type) const {
  const PlayerState& p = players_[static_cast<size_t>(player)];
  return p.minerals >= type.mineralPrice() && p.gas >= type.gasPrice();
}

bool MiniRts::CanGatherFrom(int worker, int target) const {
  if (worker < 0 || target < 0 || static_cast<size_t>(target) >= units_.size()) return false;
  const UnitState& w = units_[static_cast<size_t>(worker)];
  const UnitState& t = units_[static_cast<size_t>(target)];
  if (!w.exists || !w.completed || !w.type.isWorker() || w.player != kSelf) return false;
  if (w.order == Order::kConstructing || !t.exists) return false;
  if (t.type.isMineralField()) return true;
  return t.type.isRefinery() && t.completed && t.player == w.player;
}

bool MiniRts::Gather(int worker, int target) {
  if (!CanGatherFrom(worker, target)) return false;
  Release(worker);
  UnitState& w = units_[static_cast<size_t>(worker)];
  w.target = target;
  w.last_command_frame = frame_;
  w.build_type = UnitTypes::None;
  w.order = w.carrying != 0 ? Order::kReturnCargo : Order::kMoveToMine;
  return true;
}

bool MiniRts::CanTrain(int producer, UnitType type) const {
  if (producer < 0 || static_cast<size_t>(producer) >= units_.size()) return false;
  const UnitState& p = units_[static_cast<size_t>(producer)];
  if (!p.exists || !p.completed || p.player != kSelf) return false;
  if (type.whatBuilds().first != p.type || type.isBuilding()) return false;
  if (static_cast<int>(p.queue.size()) >= kQueueLimit || !CanAfford(p.player, type)) return false;
  return players_[static_cast<size_t>(p.player)].supply_used + type.supplyRequired() <= SupplyTotal(p.player);
}

bool MiniRts::Train(int producer, UnitType type) {
  if (!CanTrain(producer, type)) return false;
  UnitState& p = units_[static_cast<size_t>(producer)];
  PlayerState& pl = players_[static_cast<size_t>(p.player)];
  pl.minerals -= type.mineralPrice();
  pl.gas -= type.gasPrice();
  pl.supply_used += type.supplyRequired();
  if (p.queue.empty()) p.train_left = type.buildTime();
  p.queue.push_back(type);
  p.last_command_frame = frame_;
  return true;
}

bool MiniRts::Build(int worker, UnitType type, TilePosition tile) {
  if (worker < 0 || static_cast<size_t>(worker) >= units_.size()) return false;
  const UnitState& w = units_[static_cast<size_t>(worker)];
  if (!w.exists || !w.completed || !w.type.isWorker() || w.player != kSelf) return false;
  if (w.order == Order::kConstructing || !type.isBuilding() || type.whatBuilds().first != w.type) return false;
  if (!CanAfford(w.player, type) || !canBuildHere(tile, type, unit_ptr(worker))) return false;
  Release(worker);
  UnitState& mw = units_[static_cast<size_t>(worker)];
  mw.order = Order::kMoveToBuild;
  mw.build_type = type;
  mw.build_tile = tile;
  mw.target = -1;
  mw.last_command_frame = frame_;
  return true;
}

bool MiniRts::Stop(int unit) {
  UnitState& u = units_[static_cast<size_t>(unit)];
  if (!u.exists || u.player != kSelf || u.order == Order::kConstructing) return false;
  if (u.type.isWorker()) Release(unit);
  u.order = Order::kNone;
  u.build_type = UnitTypes::None;
  u.last_command_frame = frame_;
  return true;
}

bool MiniRts::ReturnCargo(int worker) {
  UnitState& w = units_[static_cast<size_t>(worker)];
  if (!w.exists || w.carrying == 0 || w.player != kSelf || w.order == Order::kConstructing) return false;
  Release(worker);
  w.order = Order::kReturnCargo;
  w.last_command_frame = frame_;
  return true;
}

bool MiniRts::BuildReserved(TilePosition tile, UnitType type) const {
  for (const UnitState& w : units_) {
    if (!w.exists || w.order != Order::kMoveToBuild) continue;
    const TilePosition o = w.build_tile;
    const UnitType ot = w.build_type;
    if (tile.x < o.x + ot.tileWidth() && o.x < tile.x + type.tileWidth() && tile.y < o.y + ot.tileHeight() &&
        o.y < tile.y + type.tileHeight()) {
      return true;
    }
  }
  return false;
}

bool MiniRts::TileFree(int tx, int ty, int ignore_unit) const {
  for (size_t i = 0; i < units_.size(); ++i) {
    const UnitState& u = units_[i];
    if (!u.exists || static_cast<int>(i) == ignore_unit) continue;
    if (!u.type.isBuilding() && !u.type.isResourceContainer()) continue;
    const int left = static_cast<int>(u.x - HalfWidth(u.type)) / 32;
    const int top = static_cast<int>(u.y - HalfHeight(u.type)) / 32;
    if (tx >= left && tx < left + u.type.tileWidth() && ty >= top && ty < top + u.type.tileHeight()) return false;
  }
  return true;
}

Unit MiniRts::getUnit(int unitID) const {
  return unitID >= 0 && static_cast<size_t>(unitID) < units_.size() ? unit_ptr(unitID) : nullptr;
}

Unitset MiniRts::getUnitsInRectangle(int left, int top, int right, int bottom, const UnitFilter& pred) const {
  Unitset out;
  for (Unit u : all_units_) {
    const Position p = u->getPosition();
    if (p.x < left || p.x > right || p.y < top || p.y > bottom) continue;
    if (pred.isValid() && !pred(u)) continue;
    out.insert(u);
  }
  return out;
}

bool MiniRts::isBuildable(int tileX, int tileY, bool includeBuildings) const {
  if (tileX < 0 || tileY < 0 || tileX >= options_.map_tiles || tileY >= options_.map_tiles) return false;
  return !includeBuildings || TileFree(tileX, tileY, -1);
}

bool MiniRts::isVisible(int tileX, int tileY) const { return isBuildable(tileX, tileY, false); }
bool MiniRts::isExplored(int tileX, int tileY) const { return isBuildable(tileX, tileY, false); }

bool MiniRts::canBuildHere(TilePosition position, UnitType type, Unit builder, bool) {
  if (!type.isBuilding()) return false;
  if (builder != nullptr && builder->getType() != type.whatBuilds().first) return false;
  const int w = type.tileWidth();
  const int h = type.tileHeight();
  if (position.x < 0 || position.y < 0 || position.x + w > options_.map_tiles || position.y + h > options_.map_tiles) {
    return false;
  }
  if (type.isRefinery()) {
    for (Unit g : geysers_) {
      if (g->getTilePosition() != position) continue;
      for (Unit u : all_units_) {
        if (u->getType().isRefinery() && u->getTilePosition() == position) return false;
      }
      return true;
    }
    return false;
  }
  for (int y = position.y; y < position.y + h; ++y) {
    for (int x = position.x; x < position.x + w; ++x) {
      if (!TileFree(x, y, -1)) return false;
    }
  }
  if (type.isResourceDepot()) {  // as in the game: no depot within 3 tiles of a resource
    for (Unit r : all_units_) {
      if (!r->getType().isResourceContainer()) continue;
      const TilePosition t = r->getTilePosition();
      if (t.x < position.x + w + 3 && position.x < t.x + r->getType().tileWidth() + 3 &&
          t.y < position.y + h + 3 && position.y < t.y + r->getType().tileHeight() + 3) {
        return false;
      }
    }
  }
  return true;
}

bool MiniRts::canMake(UnitType type, Unit builder) const {
  const UnitType maker = type.whatBuilds().first;
  if (maker == UnitTypes::None || !CanAfford(kSelf, type)) return false;
  if (!type.isBuilding() &&
      players_[kSelf].supply_used + type.supplyRequired() > SupplyTotal(kSelf)) {
    return false;
  }
  if (builder != nullptr) return builder->getType() == maker && builder->getPlayer() == self();
  return CountUnits(kSelf, maker, true, false) > 0;
}

void MiniRts::vPrintf(const char* format, va_list args) {
  char buffer[512];
  std::vsnprintf(buffer, sizeof buffer, format, args);
  text_.emplace_back(buffer);
}

void MiniRts::vSendTextEx(bool, const char* format, va_list args) { vPrintf(format, args); }

}  // namespace Standin
}  // namespace BWAPI
