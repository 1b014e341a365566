# Annotations of the model 'hunter' (hunter.live): a Wumpus World hunter that really plays.
# The decisions are here (which branch of Act, in which order, under which condition); the
# reasoning (map, pit and wumpus inference, safe paths, shots) is the user C++ of hunter_play.cc
# over hunter_knowledge.h. Expressions are event[condition]/action; empty = unguarded.
framework: wumpus

# What the knowledge says after this move's percept: `sense` writes these before Act chooses.
variables:
  knows: {type: bool, init: false, doc: "init made this blackboard's knowledge (kept across tries, new per world)"}
  glitterHere: {type: bool, init: false, doc: "the gold is on this square"}
  hasGold: {type: bool, init: false, doc: "the hunter holds the gold"}
  atHome: {type: bool, init: true, doc: "the hunter is on (1,1), where it can climb out"}
  goldWithinReach: {type: bool, init: false, doc: "the gold's square is known from an earlier try and a safe path or a shot leads there"}
  safeUnvisited: {type: bool, init: false, doc: "a provably safe unvisited square can be reached over safe squares"}
  shotWorthIt: {type: bool, init: false, doc: "the arrow is left and a shot would make an unsafe square safe"}
  climbed: {type: bool, init: false, doc: "the last move was CLIMB: at (1,1) it ends the try"}

events:

transitions:
  "start -> init": ""
  "init -> Hunt~": "/climbed = false"
  "Hunt~ -> end": ""
  # One move per step while in the cave: take in the percept, then act.
  "start -> Hunt": ""
  "Hunt -> Hunt": "[!climbed]"
  "start -> sense": ""
  "sense -> Act": ""
  "Act -> end": ""
  "start -> choice": ""
  # The policy, first match wins (guarded branches in model order; giveUp is the else).
  "choice -> grab": "[glitterHere && !hasGold]"
  "choice -> climb": "[hasGold && atHome]"
  "choice -> goHome": "[hasGold]"
  "choice -> fetchGold": "[goldWithinReach]"
  "choice -> explore": "[safeUnvisited]"
  "choice -> shoot": "[shotWorthIt]"
  # Nothing safe is left to try: walk home without the gold and climb out.
  "choice -> giveUp": ""
  "giveUp -> end": ""
  "shoot -> end": ""
  "explore -> end": ""
  "fetchGold -> end": ""
  "goHome -> end": ""
  "climb -> end": ""
  "grab -> end": ""

# Every activity is user code in hunter_play.cc (the knowledge must see each move it makes).
activities:
  init: {call: "hunter::play::Init", header: "hunter_play.h"}
  sense: {call: "hunter::play::Sense", header: "hunter_play.h"}
  grab: {call: "hunter::play::Grab", header: "hunter_play.h"}
  climb: {call: "hunter::play::Climb", header: "hunter_play.h"}
  goHome: {call: "hunter::play::MoveHome", header: "hunter_play.h"}
  fetchGold: {call: "hunter::play::FetchGold", header: "hunter_play.h"}
  explore: {call: "hunter::play::Explore", header: "hunter_play.h"}
  shoot: {call: "hunter::play::Shoot", header: "hunter_play.h"}
  giveUp: {call: "hunter::play::MoveHome", header: "hunter_play.h"}
