// Definitions for the base-code stand-in headers (base_standin/): a scripted world, no physics.
// NaoBehavior::Think calls selectSkill() while playing and, like the base code's composeAction(), says
// its team message in its slot: cycle c with c % (2 * NUM_AGENTS) == 2 * (unum - 1).
#include "fake_base_code.h"

#include <cmath>

#include "behaviors/naobehavior.h"

namespace fake_base {
World& TheWorld() {
  static World world;
  return world;
}
}  // namespace fake_base

using fake_base::TheWorld;
using fake_base::World;

VecPosition::VecPosition(double vx, double vy, double vz, CoordSystemT) : m_x(vx), m_y(vy), m_z(vz) {}
VecPosition VecPosition::operator-() const { return VecPosition(-m_x, -m_y, -m_z); }
VecPosition VecPosition::operator+(const VecPosition& p) const { return VecPosition(m_x + p.m_x, m_y + p.m_y, m_z + p.m_z); }
VecPosition VecPosition::operator-(const VecPosition& p) const { return VecPosition(m_x - p.m_x, m_y - p.m_y, m_z - p.m_z); }
VecPosition VecPosition::operator*(const double& d) const { return VecPosition(m_x * d, m_y * d, m_z * d); }
bool VecPosition::setX(double dX) { m_x = dX; return true; }
double VecPosition::getX() const { return m_x; }
bool VecPosition::setY(double dY) { m_y = dY; return true; }
double VecPosition::getY() const { return m_y; }
bool VecPosition::setZ(double dZ) { m_z = dZ; return true; }
double VecPosition::getZ() const { return m_z; }
double VecPosition::getDistanceTo(const VecPosition p) { return (*this - p).getMagnitude(); }
double VecPosition::getMagnitude() const { return std::sqrt(m_x * m_x + m_y * m_y + m_z * m_z); }
double VecPosition::getTheta() const { return std::atan2(m_y, m_x) * 180.0 / 3.14159265358979323846; }
VecPosition VecPosition::normalize() {
  const double m = getMagnitude();
  return m > 0 ? *this * (1.0 / m) : *this;
}

WorldModel::WorldModel() = default;
WorldModel::~WorldModel() = default;
WorldObject* WorldModel::getWorldObject(int) {
  static WorldObject none{};
  return &none;
}
VecPosition WorldModel::getMyPosition() const { return VecPosition(-1.5, 0, 0); }
double WorldModel::getMyAngDeg() const { return 0; }
double WorldModel::getLastBallSightingTime() const { return TheWorld().ball_seen; }
unsigned long WorldModel::getCycle() const { return static_cast<unsigned long>(TheWorld().time * 50 + 0.1); }
int WorldModel::getScoreLeft() const { return 0; }
int WorldModel::getScoreRight() const { return 0; }
double WorldModel::getTime() const { return TheWorld().time; }
double WorldModel::getGameTime() const { return TheWorld().time; }
int WorldModel::getPlayMode() const { return TheWorld().play_mode; }
int WorldModel::getUNum() const { return TheWorld().unum; }
int WorldModel::getSide() { return SIDE_LEFT; }
VecPosition WorldModel::getBall() const { return VecPosition(0, 0, 0); }
VecPosition WorldModel::getTeammate(const int&) const { return VecPosition(); }
bool WorldModel::isLocalized() const { return true; }
bool WorldModel::isFallen() const { return TheWorld().fallen; }
VecPosition WorldModel::g2l(const VecPosition& global) const { return global - getMyPosition(); }
VecPosition WorldModel::l2g(const VecPosition& local) const { return local + getMyPosition(); }
double WorldModel::getTeammateLastHeardTime(int) const { return -1; }

Behavior::Behavior() = default;
Behavior::~Behavior() = default;

NaoBehavior::NaoBehavior(const std::string, int, const std::map<std::string, std::string>& namedParams_,
                         const std::string&)
    : namedParams(namedParams_), worldModel(new WorldModel()), me(-1.5, 0, 0), ball(0, 0, 0) {}
NaoBehavior::~NaoBehavior() { delete worldModel; }
std::string NaoBehavior::Init() { return ""; }
std::string NaoBehavior::getMonMessage() { return ""; }
SkillType NaoBehavior::selectSkill() { return SKILL_STAND; }
void NaoBehavior::beam(double& beamX, double& beamY, double& beamAngle) {
  beamX = -HALF_FIELD_X + TheWorld().unum;
  beamY = 0;
  beamAngle = 0;
}
SkillType NaoBehavior::getWalk(const double&, const double&, double, bool) { return SKILL_WALK_OMNI; }
SkillType NaoBehavior::goToTargetRelative(const VecPosition&, const double&, double, bool, WalkRequestBlock::ParamSet) {
  return SKILL_WALK_OMNI;
}
SkillType NaoBehavior::goToTarget(const VecPosition&) { return SKILL_WALK_OMNI; }
SkillType NaoBehavior::kickBall(const int, const VecPosition&, const double) { return SKILL_KICK_LEFT_LEG; }
void NaoBehavior::getTargetDistanceAndAngle(const VecPosition& target, double& distance, double& angle) {
  const VecPosition rel = worldModel->g2l(target);
  distance = rel.getMagnitude();
  angle = rel.getTheta();
}
bool NaoBehavior::improperPlayMode() { return TheWorld().play_mode != PM_PLAY_ON; }

std::string NaoBehavior::Think(const std::string&) {
  const World& w = TheWorld();
  std::string action = "(he1 0)";
  if (!w.fallen && !improperPlayMode()) {
    ++TheWorld().select_calls;
    selectSkill();
  }
  const long cycle = static_cast<long>(w.time * 50 + 0.1);
  if (w.base_can_say && cycle % (NUM_AGENTS * 2) == (w.unum - 1) * 2) action += "(say abcDEF012xyz)";
  return action;
}
