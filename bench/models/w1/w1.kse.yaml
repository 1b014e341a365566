# Annotations of W1 (docs/benchmarks.md): the guards choose the move; the activities (w1_agent.h) do the
# percept copy and the moves, shared with the switch reference in bench/reference.h.
framework: console

variables:
  stench: bool
  breeze: bool
  glitter: bool
  bump: bool
  scream: bool
  x: {type: int, init: 0}
  y: {type: int, init: 0}
  dir: {type: int, init: 0, doc: "0=E 1=N 2=W 3=S"}
  hasGold: {type: bool, init: false}
  hasArrow: {type: bool, init: true}
  lastAction: {type: int, init: -1}
  next: {type: int, init: 0, doc: "index of the next percept byte"}

events:

transitions:
  "start -> Init": ""
  "Init -> Play~": ""
  "Play~ -> end": ""
  "start -> Percept": ""
  "Percept -> Move": ""
  "Move -> end": ""
  "start -> choice": ""
  "choice -> Grab": "[glitter && !hasGold]"
  "choice -> Climb": "[hasGold && x == 0 && y == 0]"
  "choice -> Shoot": "[stench && hasArrow && !scream]"
  "choice -> TurnLeft": "[bump]"
  "choice -> TurnRight": "[breeze]"
  "choice -> Forward": ""
  "Forward -> end": ""
  "TurnRight -> end": ""
  "TurnLeft -> end": ""
  "Shoot -> end": ""
  "Climb -> end": ""
  "Grab -> end": ""
  "start -> Play": ""
  "Play -> Play": ""

activities:
  Init: {call: "w1::Init", header: "w1_agent.h"}
  Percept: {call: "w1::Percept", header: "w1_agent.h"}
  Grab: {call: "w1::Grab", header: "w1_agent.h"}
  Climb: {call: "w1::Climb", header: "w1_agent.h"}
  Shoot: {call: "w1::Shoot", header: "w1_agent.h"}
  TurnLeft: {call: "w1::TurnLeft", header: "w1_agent.h"}
  TurnRight: {call: "w1::TurnRight", header: "w1_agent.h"}
  Forward: {call: "w1::Forward", header: "w1_agent.h"}
