# Annotations of the model 'Goalie' (Goalie.live): a real Kouretes goalie. Every `+` loop is
# throttled with the Kouretes timer idiom: START -> x arms a timer, x -> x runs again once it
# expired and the loop condition holds, x -> END when the condition fails.
# Expressions are event[condition]/action; action (docs/annotations.md); empty = unguarded.
framework: console

# Until a RoboCup profile provides the world model, the host writes these before every step.
variables:
  playing: {type: bool, init: false, doc: "the game state is 'playing'"}
  ready: {type: bool, init: false, doc: "the game state is 'ready': walk to the goal"}
  gameOver: {type: bool, init: false, doc: "the game has ended"}
  localized: {type: bool, init: false, doc: "the robot knows where it is on the field"}
  atPosition: {type: bool, init: false, doc: "the robot stands in its goal"}
  ballSeen: {type: bool, init: false, doc: "the ball is in sight"}
  ballDistance: {type: double, init: 10, doc: "distance to the ball in metres"}
  ballApproaching: {type: bool, init: false, doc: "the ball moves towards the goal"}
  kicks: {type: int, init: 0, doc: "kicks tried on this approach"}

events:

transitions:
  "(NonPlaying|Playing)/start -> choice": ""
  "choice -> NonPlaying": "[!playing]"
  "choice -> Playing": ""
  "Playing -> end": ""
  "NonPlaying -> end": ""
  "start -> NoPLay": ""
  "NoPLay -> [GoToPosition+]": ""
  "[GoToPosition+] -> end": ""
  "NonPlaying/[GoToPosition+]/GoToPosition+/start -> GoToPosition": "/TimeoutAction.walk.100"
  "NonPlaying/[GoToPosition+]/GoToPosition+/GoToPosition -> GoToPosition": "[TimeoutCheck(walk) && !atPosition]/TimeoutAction.walk.100"
  "NonPlaying/[GoToPosition+]/GoToPosition+/GoToPosition -> end": "[atPosition]"
  "NonPlaying/[GoToPosition+]/start -> choice": ""
  # Walk to the goal only in the 'ready' state.
  "NonPlaying/[GoToPosition+]/choice -> GoToPosition+": "[ready && !atPosition]"
  "NonPlaying/[GoToPosition+]/choice -> end": ""
  "NonPlaying/[GoToPosition+]/GoToPosition+ -> end": ""
  "start -> [Localize+]": ""
  "[Localize+] -> [GoToPosition+]": ""
  "[GoToPosition+] -> MakeAction": ""
  "MakeAction -> end": ""
  "start -> Localize": "/TimeoutAction.localize.200"
  "Localize -> Localize": "[TimeoutCheck(localize) && !localized]/TimeoutAction.localize.200"
  "Localize -> end": "[localized]"
  "[Localize+]/start -> choice": ""
  "choice -> Localize+": "[!localized]"
  "[Localize+]/choice -> end": ""
  "Localize+ -> end": ""
  "Playing/[GoToPosition+]/GoToPosition+/start -> GoToPosition": "/TimeoutAction.walk.100"
  "Playing/[GoToPosition+]/GoToPosition+/GoToPosition -> GoToPosition": "[TimeoutCheck(walk) && !atPosition]/TimeoutAction.walk.100"
  "Playing/[GoToPosition+]/GoToPosition+/GoToPosition -> end": "[atPosition]"
  "Playing/[GoToPosition+]/start -> choice": ""
  "Playing/[GoToPosition+]/choice -> GoToPosition+": "[!atPosition]"
  "Playing/[GoToPosition+]/choice -> end": ""
  "Playing/[GoToPosition+]/GoToPosition+ -> end": ""
  "MakeAction/start -> choice": ""
  # Look for the ball; clear it when it is near the goal; kick it when at the feet; else watch it.
  "choice -> Scan+": "[!ballSeen]"
  "choice -> ApproachBall+": "[ballSeen && ballDistance < 1.0 && ballDistance >= 0.25]"
  "choice -> Kick+": "[ballSeen && ballDistance < 0.25]/kicks = 0"
  "choice -> FollowBall": ""
  "FollowBall -> end": ""
  "Kick+ -> end": ""
  "ApproachBall+ -> end": ""
  "Scan+ -> end": ""
  "start -> Scan": "/TimeoutAction.scan.250"
  "Scan -> Scan": "[TimeoutCheck(scan) && !ballSeen]/TimeoutAction.scan.250"
  "Scan -> end": "[ballSeen]"
  "start -> ApproachBall": "/TimeoutAction.approach.100"
  "ApproachBall -> ApproachBall": "[TimeoutCheck(approach) && ballSeen && ballDistance >= 0.25]/TimeoutAction.approach.100"
  "ApproachBall -> end": "[!ballSeen || ballDistance < 0.25]"
  "start -> Kick": "/kicks += 1"
  "Kick -> Kick": "[ballSeen && ballDistance < 0.25 && kicks < 3]/kicks += 1"
  "Kick -> end": "[!ballSeen || ballDistance >= 0.25 || kicks >= 3]"
  "start -> Stare+": ""
  "Stare+ -> [SpecialAction]": ""
  "[SpecialAction] -> end": ""
  "start -> Stare": "/TimeoutAction.stare.100"
  "Stare -> Stare": "[TimeoutCheck(stare) && ballSeen && !ballApproaching]/TimeoutAction.stare.100"
  "Stare -> end": "[!ballSeen || ballApproaching]"
  "[SpecialAction]/start -> choice": ""
  # Dive (the special action) only for a ball coming at the goal.
  "choice -> SpecialAction": "[ballApproaching]"
  "[SpecialAction]/choice -> end": ""
  "SpecialAction -> end": ""
  "start -> (NonPlaying|Playing)": ""
  "(NonPlaying|Playing) -> (NonPlaying|Playing)": "[!gameOver]"
  "(NonPlaying|Playing) -> end": ""

# Basic activities: empty = a user skeleton, a profile activity name, or
# `{call: "ns::Function", header: "file.h"}`.
activities:
  NoPLay:
  GoToPosition:
  Localize:
  Scan:
  ApproachBall:
  Kick:
  Stare:
  SpecialAction:
