// A scripted stand-in server for the base-code headers of base_standin/: what the say/hear test sets.
// The definitions (fake_base_code.cc) make the stand-in headers linkable, so generated behaviors run in a
// test; they model no physics, only the getters the glue reads and NaoBehavior::Think's say slot.
#pragma once

#include <string>

namespace fake_base {

struct World {
  double time = 0;           // server time (s); one cycle is 0.02 s
  int play_mode = 3;         // PM_PLAY_ON
  int unum = 1;
  double ball_seen = -1;     // server time of the last ball sighting (-1: never)
  bool fallen = false;
  bool base_can_say = true;  // the base code has a team message for its slot (it trusts its vision)
  int select_calls = 0;      // selectSkill() calls
};

/// The one world every fake WorldModel reads (the tests run one agent at a time).
World& TheWorld();

}  // namespace fake_base
