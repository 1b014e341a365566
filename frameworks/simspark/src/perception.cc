// Typed perceptors of one SimSpark server message: walks the flat S-expression tree.
#include "simspark/perception.h"

namespace kse::simspark {
namespace {

constexpr std::array<std::string_view, kJointCount> kJointNames = {
    "hj1",  "hj2",  "raj1", "raj2", "raj3", "raj4", "laj1", "laj2", "laj3", "laj4", "rlj1",
    "rlj2", "rlj3", "rlj4", "rlj5", "rlj6", "llj1", "llj2", "llj3", "llj4", "llj5", "llj6"};
constexpr std::array<std::string_view, kJointCount> kEffectorNames = {
    "he1",  "he2",  "rae1", "rae2", "rae3", "rae4", "lae1", "lae2", "lae3", "lae4", "rle1",
    "rle2", "rle3", "rle4", "rle5", "rle6", "lle1", "lle2", "lle3", "lle4", "lle5", "lle6"};
constexpr std::array<std::string_view, kLandmarkCount> kLandmarkNames = {
    "F1L", "F2L", "F1R", "F2R", "G1L", "G2L", "G1R", "G2R"};
constexpr std::array<std::string_view, 22> kPlayModeNames = {
    "unknown",         "BeforeKickOff",    "KickOff_Left",       "KickOff_Right",
    "PlayOn",          "KickIn_Left",      "KickIn_Right",       "corner_kick_left",
    "corner_kick_right", "goal_kick_left", "goal_kick_right",    "offside_left",
    "offside_right",   "GameOver",         "Goal_Left",          "Goal_Right",
    "free_kick_left",  "free_kick_right",  "direct_free_kick_left", "direct_free_kick_right",
    "pass_left",       "pass_right"};

class Walker {
 public:
  Walker(const SexpDocument& doc, std::string* error) : doc_(doc), error_(error) {}

  bool Fail(std::int32_t node, std::string_view what) {
    if (error_ != nullptr) {
      *error_ = "bad " + std::string(what) + " at offset " +
                std::to_string(node >= 0 ? doc_.node(node).begin : 0) + ": '" +
                std::string(doc_.Text(node).substr(0, 60)) + "'";
    }
    return false;
  }

  // Reads `count` numbers from the atoms after the head of `list`.
  bool Numbers(std::int32_t list, double* out, int count) {
    std::int32_t c = doc_.Next(doc_.First(list));
    for (int k = 0; k < count; ++k, c = doc_.Next(c)) {
      if (!doc_.IsAtom(c) || !ParseNumber(doc_.Text(c), &out[k])) return false;
    }
    return c < 0;
  }
  bool Vec(std::int32_t list, Vec3* v) {
    double a[3];
    if (list < 0 || !Numbers(list, a, 3)) return false;
    *v = Vec3{a[0], a[1], a[2]};
    return true;
  }
  bool Pol(std::int32_t list, Polar* p) {
    double a[3];
    if (list < 0 || doc_.Head(list) != "pol" || !Numbers(list, a, 3)) return false;
    *p = Polar{a[0], a[1], a[2]};
    return true;
  }
  // The atom after the head of (name X).
  std::string_view Value(std::int32_t parent, std::string_view name) {
    std::int32_t c = doc_.FindChild(parent, name);
    std::int32_t v = doc_.At(c, 1);
    return doc_.IsAtom(v) && doc_.Next(v) < 0 ? doc_.Text(v) : std::string_view();
  }
  bool NumberValue(std::int32_t parent, std::string_view name, double* out) {
    return ParseNumber(Value(parent, name), out);
  }

  bool Time(std::int32_t n, Perception* p) {
    if (!NumberValue(n, "now", &p->now)) return Fail(n, "time");
    p->has_time = true;
    return true;
  }

  bool GameState(std::int32_t n, Perception* p) {
    GameStatePercept& gs = p->game_state;
    gs.present = true;
    for (std::int32_t c = doc_.Next(doc_.First(n)); c >= 0; c = doc_.Next(c)) {
      std::string_view key = doc_.Head(c);
      std::int32_t v = doc_.At(c, 1);
      bool known = key == "t" || key == "pm" || key == "sl" || key == "sr" || key == "unum" ||
                   key == "team";
      if (!known) continue;  // fields of other server variants, e.g. (ti () ()) of the SPL one
      if (!doc_.IsAtom(v)) return Fail(n, "GS");
      std::string_view value = doc_.Text(v);
      bool ok = true;
      if (key == "t") {
        ok = ParseNumber(value, &gs.game_time);
      } else if (key == "pm") {
        gs.play_mode = PlayModeFromName(value);
      } else if (key == "sl") {
        ok = ParseInt(value, &gs.score_left);
      } else if (key == "sr") {
        ok = ParseInt(value, &gs.score_right);
      } else if (key == "unum") {
        ok = ParseInt(value, &gs.unum);
      } else if (key == "team") {
        gs.side = value == "left" ? Side::kLeft : value == "right" ? Side::kRight : Side::kUnknown;
      }
      if (!ok) return Fail(c, "GS field");
    }
    return true;
  }

  bool Joint(std::int32_t n, Perception* p) {
    int joint = JointFromName(Value(n, "n"));
    double angle = 0;
    if (!NumberValue(n, "ax", &angle)) return Fail(n, "HJ");
    if (joint < 0) return true;  // a joint of another robot model
    p->joint_seen[static_cast<std::size_t>(joint)] = true;
    p->joint_deg[static_cast<std::size_t>(joint)] = angle;
    return true;
  }

  bool Foot(std::int32_t n, Perception* p) {
    std::string_view name = Value(n, "n");
    FootPressure* foot = name == "lf" ? &p->left_foot : name == "rf" ? &p->right_foot : nullptr;
    if (foot == nullptr) return true;
    if (!Vec(doc_.FindChild(n, "c"), &foot->point) || !Vec(doc_.FindChild(n, "f"), &foot->force)) {
      return Fail(n, "FRP");
    }
    foot->contact = true;
    return true;
  }

  bool Player(std::int32_t n, SeenPlayer* player) {
    for (std::int32_t c = doc_.Next(doc_.First(n)); c >= 0; c = doc_.Next(c)) {
      std::string_view key = doc_.Head(c);
      if (key == "team") {
        player->team = std::string(Value(n, "team"));
      } else if (key == "id") {
        if (!ParseInt(doc_.Text(doc_.At(c, 1)), &player->id)) return Fail(c, "player id");
      } else if (!key.empty()) {
        SeenPlayer::Part part;
        part.name = std::string(key);
        if (!Pol(doc_.At(c, 1), &part.pos)) return Fail(c, "player part");
        player->parts.push_back(std::move(part));
      }
    }
    return true;
  }

  bool See(std::int32_t n, Perception* p) {
    VisionPercept& v = p->vision;
    v.present = true;
    for (std::int32_t c = doc_.Next(doc_.First(n)); c >= 0; c = doc_.Next(c)) {
      std::string_view key = doc_.Head(c);
      if (key == "B") {
        if (!Pol(doc_.At(c, 1), &v.ball)) return Fail(c, "ball");
        v.ball_seen = true;
      } else if (key == "L") {
        SeenLine line;
        if (!Pol(doc_.At(c, 1), &line.begin) || !Pol(doc_.At(c, 2), &line.end)) {
          return Fail(c, "line");
        }
        v.lines.push_back(line);
      } else if (key == "P") {
        v.players.emplace_back();
        if (!Player(c, &v.players.back())) return false;
      } else {
        for (int k = 0; k < kLandmarkCount; ++k) {
          if (key != kLandmarkNames[static_cast<std::size_t>(k)]) continue;
          if (!Pol(doc_.At(c, 1), &v.landmark[static_cast<std::size_t>(k)])) {
            return Fail(c, "landmark");
          }
          v.landmark_seen[static_cast<std::size_t>(k)] = true;
        }
      }
    }
    return true;
  }

  bool Hear(std::int32_t n, Perception* p) {
    // (hear TEAM TIME self|DIR TEXT) on 0.7.x; (hear TIME self|DIR TEXT) on older servers.
    int count = doc_.Count(n);
    if (count != 4 && count != 5) return Fail(n, "hear");
    for (std::int32_t c = doc_.First(n); c >= 0; c = doc_.Next(c)) {
      if (!doc_.IsAtom(c)) return Fail(n, "hear");
    }
    int k = 1;
    HearPercept h;
    if (count == 5) h.team = std::string(doc_.Text(doc_.At(n, k++)));
    if (!ParseNumber(doc_.Text(doc_.At(n, k++)), &h.game_time)) return Fail(n, "hear time");
    std::string_view from = doc_.Text(doc_.At(n, k++));
    if (from == "self") {
      h.self = true;
    } else if (!ParseNumber(from, &h.direction)) {
      return Fail(n, "hear direction");
    }
    h.message = std::string(doc_.Text(doc_.At(n, k)));
    p->hear.push_back(std::move(h));
    return true;
  }

  bool Top(std::int32_t n, Perception* p) {
    std::string_view head = doc_.Head(n);
    if (head == "time") return Time(n, p);
    if (head == "GS") return GameState(n, p);
    if (head == "GYR") {
      if (!Vec(doc_.FindChild(n, "rt"), &p->gyro)) return Fail(n, "GYR");
      p->has_gyro = true;
      return true;
    }
    if (head == "ACC") {
      if (!Vec(doc_.FindChild(n, "a"), &p->acc)) return Fail(n, "ACC");
      p->has_acc = true;
      return true;
    }
    if (head == "HJ") return Joint(n, p);
    if (head == "FRP") return Foot(n, p);
    if (head == "See") return See(n, p);
    if (head == "hear") return Hear(n, p);
    return true;  // perceptors this framework does not use (AgentState, mypos, ...)
  }

 private:
  const SexpDocument& doc_;
  std::string* error_;
};

}  // namespace

std::string_view JointName(int joint) {
  return joint >= 0 && joint < kJointCount ? kJointNames[static_cast<std::size_t>(joint)] : "";
}
std::string_view EffectorName(int joint) {
  return joint >= 0 && joint < kJointCount ? kEffectorNames[static_cast<std::size_t>(joint)] : "";
}
int JointFromName(std::string_view name) {
  for (int k = 0; k < kJointCount; ++k) {
    if (kJointNames[static_cast<std::size_t>(k)] == name) return k;
  }
  return -1;
}
std::string_view LandmarkName(int landmark) {
  return landmark >= 0 && landmark < kLandmarkCount ? kLandmarkNames[static_cast<std::size_t>(landmark)]
                                                    : "";
}
std::string_view PlayModeName(PlayMode mode) {
  return kPlayModeNames[static_cast<std::size_t>(mode)];
}
PlayMode PlayModeFromName(std::string_view name) {
  for (std::size_t k = 1; k < kPlayModeNames.size(); ++k) {
    if (kPlayModeNames[k] == name) return static_cast<PlayMode>(k);
  }
  return PlayMode::kUnknown;
}

Polar SeenPlayer::Centre() const {
  for (const Part& part : parts) {
    if (part.name == "head") return part.pos;
  }
  Polar sum;
  for (const Part& part : parts) {
    sum.distance += part.pos.distance;
    sum.azimuth += part.pos.azimuth;
    sum.elevation += part.pos.elevation;
  }
  if (!parts.empty()) {
    auto n = static_cast<double>(parts.size());
    sum = Polar{sum.distance / n, sum.azimuth / n, sum.elevation / n};
  }
  return sum;
}

void Perception::Clear() {
  has_time = false;
  now = 0;
  game_state = GameStatePercept();
  has_gyro = has_acc = false;
  gyro = acc = Vec3();
  joint_seen.fill(false);
  joint_deg.fill(0);
  left_foot = right_foot = FootPressure();
  vision.present = vision.ball_seen = false;
  vision.landmark_seen.fill(false);
  vision.ball = Polar();
  vision.lines.clear();
  vision.players.clear();
  hear.clear();
}

bool PerceptionParser::Parse(std::string_view message, Perception* out, std::string* error) {
  out->Clear();
  if (!doc_.Parse(message)) {
    if (error != nullptr) {
      *error = doc_.error() + " at offset " + std::to_string(doc_.error_offset());
    }
    return false;
  }
  Walker walker(doc_, error);
  for (std::int32_t n = doc_.First(SexpDocument::kRoot); n >= 0; n = doc_.Next(n)) {
    if (!doc_.IsList(n)) return walker.Fail(n, "top-level atom");
    if (!walker.Top(n, out)) return false;
  }
  return true;
}

}  // namespace kse::simspark
