# Annotations of the model 'wumpie' (wumpie.live): the thesis's Wumpus World hunter.
# Expressions are event[condition]/action; action (docs/annotations.md); empty = unguarded.
framework: console

# The thesis variables (SPEC §5), plus bump, dir and climbed. The percepts (glitter, stench,
# breeze, bump, scream) will come from the wumpus profile's percept; until it exists they are
# model variables that the host writes before every step.
variables:
  glitter: {type: bool, init: false, doc: "percept: the gold is on this square"}
  stench: {type: bool, init: false, doc: "percept: the wumpus is on or next to this square"}
  breeze: {type: bool, init: false, doc: "percept: a pit is next to this square"}
  bump: {type: bool, init: false, doc: "percept: the last forward move hit a wall"}
  scream: {type: bool, init: false, doc: "percept: the arrow killed the wumpus"}
  turnedRight: {type: bool, init: false, doc: "the last move was a right turn"}
  turnedLeft: {type: bool, init: false, doc: "the last move was a left turn"}
  gold: {type: bool, init: false, doc: "the agent holds the gold"}
  arrow: {type: bool, init: true, doc: "the agent still has its arrow"}
  posX: {type: int, init: 1, doc: "column the agent believes it is on (1 = west wall)"}
  posY: {type: int, init: 1, doc: "row the agent believes it is on (1 = south wall)"}
  dir: {type: int, init: 0, doc: "heading: 0 right (east), 1 up, 2 left, 3 down"}
  climbed: {type: bool, init: false, doc: "the agent climbed out: the game is over"}

events:

transitions:
  "start -> init": ""
  "init -> (Play|NoPlay)+": "/posX = 1; posY = 1; dir = 0; gold = false; arrow = true; climbed = false"
  "(Play|NoPlay)+ -> end": ""
  "(Play|NoPlay)/start -> choice": ""
  # Play while still in the cave; NoPlay is the else (the game is over).
  "choice -> Play": "[!climbed]"
  "choice -> NoPlay": ""
  "NoPlay -> end": ""
  "Play -> end": ""
  "start -> percept": ""
  "percept -> Move": ""
  "Move -> end": ""
  "Move/start -> choice": ""
  # Guarded branches are tried in model order; forward is the else. Moving forward updates the
  # believed position from the heading: dx = (dir+1)%2*(1-dir), dy = dir%2*(2-dir).
  "choice -> forward": "/posX += (dir + 1) % 2 * (1 - dir); posY += dir % 2 * (2 - dir); turnedLeft = false; turnedRight = false"
  "choice -> turnLeft": "[breeze && !glitter && !gold && !turnedLeft && !turnedRight]/dir = (dir + 1) % 4; turnedLeft = true"
  # A bump means the last forward move did not happen: undo it, then turn away from the wall.
  "choice -> turnRight": "[bump && !glitter]/posX -= (dir + 1) % 2 * (1 - dir); posY -= dir % 2 * (2 - dir); dir = (dir + 3) % 4; turnedRight = true"
  "choice -> grab": "[glitter && !gold]/gold = true"
  "choice -> shoot": "[stench && arrow && !scream && !gold]/arrow = false"
  # Climb with the gold at the start square (1,1).
  "choice -> climb": "[gold && posX == 1 && posY == 1]/climbed = true"
  "climb -> end": ""
  "shoot -> end": ""
  "grab -> end": ""
  "turnRight -> end": ""
  "turnLeft -> end": ""
  "forward -> end": ""
  "start -> (Play|NoPlay)": ""
  # Keep playing until the agent has climbed out; then leave through END.
  "(Play|NoPlay) -> (Play|NoPlay)": "[!climbed]"
  "(Play|NoPlay) -> end": ""

# Basic activities: empty = a user skeleton, a profile activity name, or
# `{call: "ns::Function", header: "file.h"}`. The wumpus profile will provide these.
activities:
  init:
  NoPlay:
  percept:
  forward:
  turnLeft:
  turnRight:
  grab:
  shoot:
  climb:
