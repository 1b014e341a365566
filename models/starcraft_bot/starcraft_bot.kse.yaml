# Annotations of the model 'starcraft_bot' (starcraft_bot.live): the thesis's BWAPI bot,
# "if we find idle workers we order them to go to work".
# Expressions are event[condition]/action; action (docs/annotations.md); empty = unguarded.
framework: console

# Until the starcraft profile provides the game (Broodwar->self()->getUnits() ...), the host
# writes these before every frame.
variables:
  idleWorkers: {type: int, init: 0, doc: "workers of ours that are idle this frame"}
  ordersGiven: {type: int, init: 0, doc: "gather orders given so far"}
  gameRunning: {type: bool, init: false, doc: "between onStart and onEnd"}
  gameOver: {type: bool, init: false, doc: "onEnd was called"}

# onFrame steps the behavior once per game frame.
events:
  - frame

transitions:
  "(Play|NoPlay)/start -> choice": ""
  "choice -> Play": "[gameRunning]"
  "choice -> NoPlay": ""
  "NoPlay -> end": ""
  "Play -> end": ""
  "Play/start -> choice": ""
  # Send the idle workers to work; otherwise wait for the next frame.
  "choice -> doStuff": "[idleWorkers > 0]/ordersGiven += idleWorkers"
  "choice -> idle": ""
  "idle -> end": ""
  "doStuff -> end": ""
  "start -> (Play|NoPlay)": ""
  # One round per game frame until the game ends.
  "(Play|NoPlay) -> (Play|NoPlay)": "frame[!gameOver]"
  "(Play|NoPlay) -> end": "[gameOver]"

# Basic activities: empty = a user skeleton, a profile activity name, or
# `{call: "ns::Function", header: "file.h"}`.
activities:
  NoPlay:
  doStuff:
  idle:
