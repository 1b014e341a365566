# Annotations of the model 'starcraft_bot' (starcraft_bot.live): the thesis's BWAPI bot,
# "if we find idle workers we order them to go to work".
# Expressions are event[condition]/action; action (docs/annotations.md); empty = unguarded.
framework: starcraft

# The starcraft profile provides the game (docs/frameworks/starcraft.md): `game`, read before every
# frame; functions such as idleWorkers(); the events frame and gameEnded; the activity
# gatherIdleWorkers.
variables:
  ordersGiven: {type: int, init: 0, doc: "gather orders given so far"}

# onFrame posts `frame` and steps the behavior once per game frame.
events:

transitions:
  "(Play|NoPlay)/start -> choice": ""
  "choice -> Play": "[game.workers > 0]"
  "choice -> NoPlay": ""
  "NoPlay -> end": ""
  "Play -> end": ""
  "Play/start -> choice": ""
  # Send the idle workers to work; otherwise wait for the next frame.
  "choice -> doStuff": "[idleWorkers() > 0]/ordersGiven += idleWorkers()"
  "choice -> idle": ""
  "idle -> end": ""
  "doStuff -> end": ""
  "start -> (Play|NoPlay)": ""
  # One round per game frame until the game ends.
  "(Play|NoPlay) -> (Play|NoPlay)": "frame"
  "(Play|NoPlay) -> end": "gameEnded"

# Basic activities: empty = a user skeleton, a profile activity name, or
# `{call: "ns::Function", header: "file.h"}`.
activities:
  NoPlay: idle
  doStuff: gatherIdleWorkers
  idle: idle
