# Annotations of the model 'LogicalAgent' (LogicalAgent.live): the thesis's soccer agent.
# Expressions are event[condition]/action; action (docs/annotations.md); empty = unguarded.
framework: console

# The thesis variables (docs/original-kse.md). myInertialSens (a framework class) comes with the SimSpark
# profile; until then `fallen` stands for what the agent reads from it.
variables:
  ballFound: {type: bool, init: false, doc: "the ball is in sight"}
  horizontalAngle: {type: double, init: 0, doc: "bearing of the ball in radians, 0 = straight ahead"}
  fallen: {type: bool, init: false, doc: "the inertial sensor says the robot lies on the ground"}
  playing: {type: bool, init: false, doc: "the game state is 'playing'"}
  gameOver: {type: bool, init: false, doc: "the game has ended"}

# In the team (player_1, player_2) the striker tells its mates when it plays the ball, with
# P(sender, receiver, content) messages: inform(_, mine) while it sees the ball, inform(_, free) when
# it lost it. Alone, nobody hears them and the behavior is the thesis's.
events: [inform]

roles: {striker: 1, supporter: 2, guard: 3}

transitions:
  "start -> Init": ""
  "Init -> (Play|NoPlay)+": ""
  "(Play|NoPlay)+ -> end": ""
  "(Play|NoPlay)/start -> choice": ""
  "choice -> Play": "[playing]"
  "choice -> NoPlay": ""
  "NoPlay -> end": ""
  "Play -> end": ""
  "start -> [StandUp]": ""
  "[StandUp] -> (PlayBall|ScanBall)": ""
  "(PlayBall|ScanBall) -> end": ""
  "[StandUp]/start -> choice": ""
  # Stand up only when fallen; otherwise skip the option.
  "choice -> StandUp": "[fallen]"
  "choice -> end": ""
  "StandUp -> end": "/fallen = false"
  "(PlayBall|ScanBall)/start -> choice": ""
  "choice -> PlayBall": "[ballFound]/send inform(_, mine)"
  "choice -> ScanBall": "/send inform(_, free)"
  "ScanBall -> end": ""
  "PlayBall -> end": ""
  "PlayBall/start -> choice": ""
  # The thesis's condition, widened to both sides: walk when the ball is ahead, else turn to it.
  "choice -> Turn": ""
  "choice -> Walk": "[(ballFound==true)&&(horizontalAngle<0.1)&&(horizontalAngle>-0.1)]"
  "Walk -> end": ""
  "Turn -> end": ""
  "start -> (Play|NoPlay)": ""
  "(Play|NoPlay) -> (Play|NoPlay)": "[!gameOver]"
  "(Play|NoPlay) -> end": ""

# Basic activities are not bound here, so each framework decides: the simspark profile provides
# Init, NoPlay, StandUp, ScanBall, Turn and Walk as skills; console gets user skeletons.
