// The stand-in's perception: the message one agent gets each cycle, in the real server's order and number format.
#include "standin/standin_world.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include "simspark/angles.h"

namespace kse::simspark {
namespace {

constexpr double kCameraHeight = 0.55;
constexpr double kViewHalfAngle = 60;     // degrees, both ways
constexpr double kWeightPerFoot = 22.59;  // newtons, as the real server reports standing

void AppendPol(std::string* out, double d, double az, double el) {
  out->append("(pol ");
  AppendNumber(out, d);
  out->push_back(' ');
  AppendNumber(out, az);
  out->push_back(' ');
  AppendNumber(out, el);
  out->push_back(')');
}

}  // namespace

void AppendNumber(std::string* out, double v) {
  char buffer[32];
  int n = std::snprintf(buffer, sizeof buffer, "%.2f", v);
  out->append(buffer, static_cast<std::size_t>(n));
}

CameraView StandinServer::Impl::CameraOf(const StandinAgent& a) const {
  double height = a.fallen ? 0.1 : kCameraHeight;
  return CameraView{a.x, a.y, height, a.theta + a.joint[static_cast<int>(Joint::kHeadYaw)],
                    FieldGeometry::kHeadDown * a.joint[static_cast<int>(Joint::kHeadPitch)]};
}

// Polar coordinates of a point from the camera; false when out of view.
bool StandinServer::Impl::Observe(const CameraView& v, double x, double y, double z, double* d, double* az,
                                  double* el) {
  double dx = x - v.cx, dy = y - v.cy, dz = z - v.ch;
  double ground = std::hypot(dx, dy);
  *d = std::sqrt(ground * ground + dz * dz);
  *az = Wrap180(std::atan2(dy, dx) / kDeg - v.yaw);
  *el = std::atan2(dz, ground) / kDeg + v.down;
  return std::fabs(*az) <= kViewHalfAngle && std::fabs(*el) <= kViewHalfAngle;
}

// Clips a ground segment to the camera's wedge of view; false when nothing is left.
bool StandinServer::Impl::ClipToView(const CameraView& v, double* x1, double* y1, double* x2, double* y2) {
  double t0 = 0, t1 = 1;
  double ax = *x1 - v.cx, ay = *y1 - v.cy, bx = *x2 - v.cx, by = *y2 - v.cy;
  // Half-planes bounding the wedge: left edge and right edge, each through the camera.
  for (double edge : {v.yaw + kViewHalfAngle, v.yaw - kViewHalfAngle}) {
    double nx = -std::sin(edge * kDeg), ny = std::cos(edge * kDeg);
    double sign = edge > v.yaw ? -1.0 : 1.0;  // inside: right of the left edge, left of the right
    double fa = sign * (nx * ax + ny * ay), fb = sign * (nx * bx + ny * by);
    if (fa < 0 && fb < 0) return false;
    if (fa < 0) t0 = std::max(t0, fa / (fa - fb));
    if (fb < 0) t1 = std::min(t1, fa / (fa - fb));
  }
  if (t0 >= t1) return false;
  double sx = ax + t0 * (bx - ax), sy = ay + t0 * (by - ay);
  double ex = ax + t1 * (bx - ax), ey = ay + t1 * (by - ay);
  *x1 = v.cx + sx;
  *y1 = v.cy + sy;
  *x2 = v.cx + ex;
  *y2 = v.cy + ey;
  return true;
}

void StandinServer::Impl::AppendPlayer(std::string* out, const CameraView& v, const StandinAgent& o, bool self) const {
  struct PartPos {
    const char* name;
    double forward, left, z;
  };
  static constexpr PartPos kParts[] = {{"head", 0, 0, 0.55},
                                       {"rlowerarm", 0.15, -0.1, 0.48},
                                       {"llowerarm", 0.15, 0.1, 0.48},
                                       {"rfoot", 0.02, -0.05, 0.02},
                                       {"lfoot", 0.02, 0.05, 0.02}};
  std::string parts;
  double c = std::cos(o.theta * kDeg), s = std::sin(o.theta * kDeg);
  for (const PartPos& p : kParts) {
    if (self && std::string_view(p.name).find("lowerarm") == std::string_view::npos) continue;
    double px = o.x + c * p.forward - s * p.left, py = o.y + s * p.forward + c * p.left;
    double z = o.fallen ? 0.05 : p.z;
    double d, az, el;
    CameraView camera = v;
    if (self) camera.yaw = o.theta;  // the own arms are seen relative to the torso
    if (!Observe(camera, px, py, z, &d, &az, &el)) continue;
    parts += " (";
    parts += p.name;
    parts += ' ';
    AppendPol(&parts, d, az, el);
    parts += ')';
  }
  if (parts.empty()) return;
  *out += " (P (team " + o.team + ") (id " + std::to_string(o.unum) + ")" + parts + ")";
}

std::string StandinServer::Impl::See(const StandinAgent& a) const {
  // Lying on the ground the camera looks at the sky or into the grass: nothing in view.
  if (a.fallen) return "(See )";
  CameraView v = CameraOf(a);
  std::string out = "(See";
  double d, az, el;
  for (const StandinAgent& o : agents) {
    if (&o != &a && o.initialised) AppendPlayer(&out, v, o, false);
  }
  double mirror = a.side == Side::kRight ? -1.0 : 1.0;       // absolute landmarks, team-relative pose
  static constexpr int kOrder[] = {7, 6, 5, 4, 2, 3, 0, 1};  // G2R G1R G2L G1L F1R F2R F1L F2L
  for (int k : kOrder) {
    Vec3 w = field.LandmarkPosition(k);
    if (!Observe(v, mirror * w.x, mirror * w.y, w.z, &d, &az, &el)) continue;
    out += " (";
    out += LandmarkName(k);
    out += ' ';
    AppendPol(&out, d, az, el);
    out += ')';
  }
  if (Observe(v, ball_x, ball_y, kBallRadius, &d, &az, &el)) {
    out += " (B ";
    AppendPol(&out, d, az, el);
    out += ')';
  }
  if (a.initialised) AppendPlayer(&out, v, a, true);
  double hx = field.length / 2, hy = field.width / 2;
  const double lines[][4] = {
      {-hx, hy, hx, hy}, {-hx, -hy, hx, -hy}, {-hx, -hy, -hx, hy}, {hx, -hy, hx, hy}, {0, -hy, 0, hy}};
  for (const auto& l : lines) {
    double x1 = mirror * l[0], y1 = mirror * l[1], x2 = mirror * l[2], y2 = mirror * l[3];
    if (!ClipToView(v, &x1, &y1, &x2, &y2)) continue;
    double d1, az1, el1, d2, az2, el2;
    Observe(v, x1, y1, 0, &d1, &az1, &el1);
    Observe(v, x2, y2, 0, &d2, &az2, &el2);
    if (std::fabs(el1) > kViewHalfAngle || std::fabs(el2) > kViewHalfAngle) continue;
    out += " (L ";
    AppendPol(&out, d1, az1, el1);
    out += ' ';
    AppendPol(&out, d2, az2, el2);
    out += ')';
  }
  out += ')';
  return out;
}

std::string StandinServer::Impl::Perception(StandinAgent& a) {
  std::string out = "(time (now ";
  AppendNumber(&out, now);
  out += "))(GS";
  if (a.announce) {
    out += " (unum " + std::to_string(a.unum) + ") (team " + (a.side == Side::kLeft ? "left" : "right") + ")";
    a.announce = false;
  }
  int sl = 0, sr = 0;
  out += " (sl " + std::to_string(sl) + ") (sr " + std::to_string(sr) + ") (t ";
  AppendNumber(&out, game_time);
  out += ") (pm ";
  out += PlayModeName(mode);
  out += "))";
  for (const std::string& h : a.hears) out += h;
  // Torso frame: z up, y forward. Lying on the belly, gravity's reaction points along -y.
  double ax = 0, ay = 0, az = 9.81;
  if (a.fallen) {
    az = 0;
    ay = a.on_front ? -9.81 : 9.81;
  }
  if (!a.initialised) az = 0;  // still falling onto the field, as on the real server
  out += "(GYR (n torso) (rt 0.00 0.00 ";
  AppendNumber(&out, a.gyro_z);
  out += "))(ACC (n torso) (a ";
  AppendNumber(&out, ax);
  out += ' ';
  AppendNumber(&out, ay);
  out += ' ';
  AppendNumber(&out, az);
  out += "))";
  auto joint = [&](int j) {
    out += "(HJ (n ";
    out += JointName(j);
    out += ") (ax ";
    AppendNumber(&out, a.joint[static_cast<std::size_t>(j)]);
    out += "))";
  };
  auto foot = [&](const char* name, bool contact) {
    if (!contact || a.fallen || !a.initialised) return;
    out += "(FRP (n ";
    out += name;
    out += ") (c 0.00 -0.01 -0.01) (f 0.00 0.00 ";
    AppendNumber(&out, a.left_contact && a.right_contact ? kWeightPerFoot : 2 * kWeightPerFoot);
    out += "))";
  };
  joint(0);
  joint(1);
  if (a.perceptor_cycles % 3 == 0) out += See(a);
  for (int j = 2; j < kJointCount; ++j) {
    joint(j);
    if (j == static_cast<int>(Joint::kRLeg5)) foot("rf", a.right_contact);
    if (j == static_cast<int>(Joint::kLLeg5)) foot("lf", a.left_contact);
  }
  ++a.perceptor_cycles;
  return out;
}

}  // namespace kse::simspark
