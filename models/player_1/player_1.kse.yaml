# The supporter of the cooperative scenario (docs/frameworks/simspark.md, "The team scenario"): stays 2 m behind the ball on the own
# goal's side, and goes for the ball itself when it is within 2.5 m and the striker has not claimed
# it. The players coordinate with P(sender, receiver, content) messages (docs/annotations.md,
# "Messages"), which travel between the processes over say/hear (docs/frameworks/simspark.md):
# the striker says inform(_, mine) while it plays the ball and inform(_, free) when it lost it;
# the Listen region notes them. A claim holds for 1 s unless renewed (the striker renews it every
# turn of the team's say schedule). While this player attacks it claims the ball itself, renewed
# every 0.5 s, and says free when it supports or searches.
# Runs with LogicalAgent (the striker, role 1) and player_2 (the guard, role 3):
# frameworks/simspark/tools/team.sh gives unum k role k.
framework: simspark

variables:
  strikerOnBall: {type: bool, init: false, doc: "the striker's last message was mine"}

events: [inform]

roles: {striker: 1, supporter: 2, guard: 3}

transitions:
  "(Play|NoPlay)/choice -> Play": "[gameState.playing]"
  "(Play|NoPlay)/choice -> NoPlay": ""
  "NoPlay -> end": "[gameState.playing]"
  "[StandUp]/choice -> StandUp": "[theInertialSensor.fallen]"
  "[StandUp]/choice -> end": ""
  "StandUp -> end": "[!theInertialSensor.fallen]"
  # Attack only when the striker's claim is not current (never made, released, or 1 s old).
  "choice -> Attack": "[theBallPercept.ballFound && (theBallPercept.distance < 2.5) && (!strikerOnBall || TimeoutCheck(strikerClaim))]/send inform(_, mine); TimeoutAction.renew.500"
  "choice -> Support": "[theBallPercept.ballFound]/send inform(_, free)"
  "choice -> Search": "/send inform(_, free)"
  "Search -> end": "[theBallPercept.ballFound || theInertialSensor.fallen || !gameState.playing]"
  "Support -> end": "[!theBallPercept.ballFound || theInertialSensor.fallen || !gameState.playing || ((theBallPercept.distance < 2.5) && (!strikerOnBall || TimeoutCheck(strikerClaim)))]"
  # Leaving every 0.5 s comes straight back through the Play loop and renews the claim.
  "Attack -> end": "[TimeoutCheck(renew) || (strikerOnBall && !TimeoutCheck(strikerClaim)) || !theBallPercept.ballFound || theInertialSensor.fallen || !gameState.playing]"
  "(Play|NoPlay) -> (Play|NoPlay)": "[!gameState.gameOver]"
  # The striker's messages, whoever they are addressed to (a named receiver would also match).
  "choice -> StrikerClaims": "inform(striker, _, mine)/strikerOnBall = true; TimeoutAction.strikerClaim.1000"
  "choice -> StrikerFrees": "inform(striker, _, free)/strikerOnBall = false"
  "choice -> Over": "[gameState.gameOver]"
  "Hear -> Hear": "[!gameState.gameOver]"

activities:
  Attack: WalkToBall
  Support: SupportBall
  Search: SearchBall
  StrikerClaims: Hold
  StrikerFrees: Hold
  Over: Hold
