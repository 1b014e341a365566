# A striker written against the utaustinvilla profile's own API (the base code's names): look for the
# ball, walk to it, and within 1.5 m hand it to the base code's inverse-kinematics kick aimed at the
# opponent goal. It shows the WorldModel getters, VecPosition helpers and kickBall as an action.
# Build it into the UT Austin Villa base code: docs/frameworks/utaustinvilla.md.
framework: utaustinvilla

# Bookkeeping the actions fill from the world model (for a debugger or a trace; the kick does not need it).
variables:
  mateTwoX: {type: double, init: 0, doc: "team mate 2's x position when play resumed"}
  mateTwoHeard: {type: bool, init: false, doc: "team mate 2 was heard within the last second"}
  ballAhead: {type: bool, init: false, doc: "the ball was in front of the torso when play resumed"}
  kicks: {type: int, init: 0, doc: "how many kicks were started"}

transitions:
  "(Play|Wait)/choice -> Play": "[gameState.playing && (getPlayMode() != PM_GAME_OVER)]/mateTwoX = getX(getTeammate(2)); mateTwoHeard = (getTime() - getTeammateLastHeardTime(2)) < 1.0; ballAhead = getX(g2l(ball)) > 0.0"
  "(Play|Wait)/choice -> Wait": ""
  "Wait -> end": "[gameState.playing]"
  "Play/choice -> Look": ""
  "Play/choice -> Go": "[theBallPercept.ballFound && (getDistanceTo(me, ball) >= 1.5)]"
  "Play/choice -> Shoot": "[theBallPercept.ballFound && (getDistanceTo(me, ball) < 1.5)]/kickBall(KICK_IK, VecPosition(HALF_FIELD_X, 0.0)); kicks += 1"
  "Shoot -> end": "[!theBallPercept.ballFound || (getDistanceTo(me, ball) > 2.0) || !gameState.playing || (getX(ball) > HALF_FIELD_X)]"
  "Go -> end": "[!theBallPercept.ballFound || (getDistanceTo(getMyPosition(), getBall()) < 1.5) || !gameState.playing]"
  "Look -> end": "[theBallPercept.ballFound || !gameState.playing]"
  "(Play|Wait) -> (Play|Wait)": "[getPlayMode() != PM_GAME_OVER]"

activities:
  Wait: Stand
  Look: SearchBall
  Go: WalkToBall
  Shoot: Hold
