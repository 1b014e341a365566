# Annotations of the model 'wumpie' (wumpie.live): the thesis's Wumpus World hunter, a simple
# reactive agent for the wumpus profile (frameworks/wumpus/profile.yaml).
# Expressions are event[condition]/action; action (docs/annotations.md); empty = unguarded.
framework: wumpus

# The thesis variables (docs/original-kse.md) the agent keeps itself, plus dir and climbed. The percepts
# (Glitter, Stench, Breeze, Bump, Scream) are the profile's `percept` instance, written by the
# generated Agent::Process before every step; the move is the profile's `action`.
variables:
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
  # Every try starts at (1,1) heading east with the arrow.
  "init -> (Play|NoPlay)+": "/posX = 1; posY = 1; dir = 0; gold = false; arrow = true; climbed = false; turnedLeft = false; turnedRight = false"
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
  # One move per step. The guards exclude each other; forward is the else. Moving forward updates
  # the believed position from the heading: dx = (dir+1)%2*(1-dir), dy = dir%2*(2-dir).
  "choice -> forward": "/posX += (dir + 1) % 2 * (1 - dir); posY += dir % 2 * (2 - dir); turnedLeft = false; turnedRight = false"
  # Without the gold: turn left once on a breeze. With it: head home, south first, then west,
  # turning left (a right turn would be taken for a bump's).
  "choice -> turnLeft": "[!percept.Bump && (gold && !(posX == 1 && posY == 1) && !(posY > 1 && dir == 3) && !(posY == 1 && dir == 2) || !gold && !percept.Glitter && percept.Breeze && !turnedLeft && !turnedRight)]/dir = (dir + 1) % 4; turnedLeft = true"
  # A bump means the last forward move did not happen: undo it, then turn away from the wall.
  "choice -> turnRight": "[percept.Bump]/posX -= (dir + 1) % 2 * (1 - dir); posY -= dir % 2 * (2 - dir); dir = (dir + 3) % 4; turnedRight = true"
  "choice -> grab": "[percept.Glitter && !gold && !percept.Bump]/gold = true"
  # Shoot the one arrow on the first stench (without the gold: with it the agent leaves).
  "choice -> shoot": "[percept.Stench && arrow && !gold && !percept.Glitter && !percept.Bump && !(percept.Breeze && !turnedLeft && !turnedRight)]/arrow = false"
  # Climb with the gold at the start square (1,1).
  "choice -> climb": "[gold && posX == 1 && posY == 1 && !percept.Bump]/climbed = true"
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

# Basic activities: the six moves are the wumpus profile's; init, NoPlay and percept do nothing
# of their own (the guards read the percept), so they stay user skeletons.
activities:
  init:
  NoPlay:
  percept:
  forward: GoForward
  turnLeft: TurnLeft
  turnRight: TurnRight
  grab: Grab
  shoot: Shoot
  climb: Climb
