# Annotations of the model 'behavior' (behavior.live): the original Monas engine example, with the
# Kouretes idiom that throttles the main loop with a timer (docs/original-kse.md).
# Expressions are event[condition]/action; action (docs/annotations.md); empty = unguarded.
framework: console

variables:
  playing: {type: bool, init: false, doc: "the game state is 'playing'"}
  ballSeen: {type: bool, init: false, doc: "the ball was seen in the last frame"}
  done: {type: bool, init: false, doc: "the behavior should stop"}

events:

transitions:
  "(play|NoPlay)/start -> choice": ""
  "choice -> play": "[playing]"
  "choice -> NoPlay": ""
  "NoPlay -> end": ""
  "play -> end": ""
  "play/start -> choice": ""
  # Sit down when there is no ball to look at; otherwise scan for it.
  "choice -> SitDown": "[!ballSeen]"
  "choice -> Scan": ""
  "Scan -> end": ""
  "SitDown -> end": ""
  # START -> x arms the timer; x -> x runs again once it expired; x -> END when done.
  "start -> (play|NoPlay)": "/TimeoutAction.behavior.250"
  "(play|NoPlay) -> (play|NoPlay)": "[TimeoutCheck(behavior) && !done]/TimeoutAction.behavior.250"
  "(play|NoPlay) -> end": "[done]"

# Basic activities: empty = a user skeleton, a profile activity name, or
# `{call: "ns::Function", header: "file.h"}`.
activities:
  NoPlay:
  SitDown:
  Scan:
