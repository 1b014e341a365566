# The guard of the cooperative scenario (docs/frameworks/simspark.md, "The team scenario"): stands before the own goal between its
# centre and the ball, and clears the ball itself when it comes within 6 m of the goal line and
# no team mate has claimed it. Claims are P(sender, receiver, content) messages between the
# processes (docs/frameworks/simspark.md): the striker and the supporter say inform(_, mine)
# while they go for the ball and inform(_, free) when they stop; the Listen region notes each
# sender's last word, and a claim holds for 1 s unless renewed. While clearing, this player claims
# the ball itself, renewed every 0.5 s, and says free when it goes back to guarding.
# Runs with LogicalAgent (the striker, role 1) and player_1 (the supporter, role 2):
# frameworks/simspark/tools/team.sh gives unum k role k.
framework: simspark

variables:
  strikerOnBall: {type: bool, init: false, doc: "the striker's last message was mine"}
  supporterOnBall: {type: bool, init: false, doc: "the supporter's last message was mine"}

events: [inform]

roles: {striker: 1, supporter: 2, guard: 3}

transitions:
  "(Play|NoPlay)/choice -> Play": "[gameState.playing]"
  "(Play|NoPlay)/choice -> NoPlay": ""
  "NoPlay -> end": "[gameState.playing]"
  "[StandUp]/choice -> StandUp": "[theInertialSensor.fallen]"
  "[StandUp]/choice -> end": ""
  "StandUp -> end": "[!theInertialSensor.fallen]"
  # Clear only when neither mate's claim is current (never made, released, or 1 s old).
  "choice -> Clear": "[theBallPercept.ballFound && theBallPercept.selfLocalized && (theBallPercept.fieldX < -9) && (!strikerOnBall || TimeoutCheck(strikerClaim)) && (!supporterOnBall || TimeoutCheck(supporterClaim))]/send inform(_, mine); TimeoutAction.renew.500"
  "choice -> Guard": "/send inform(_, free)"
  "Guard -> end": "[theInertialSensor.fallen || !gameState.playing || (theBallPercept.ballFound && theBallPercept.selfLocalized && (theBallPercept.fieldX < -9) && (!strikerOnBall || TimeoutCheck(strikerClaim)) && (!supporterOnBall || TimeoutCheck(supporterClaim)))]"
  # Leaving every 0.5 s comes straight back through the Play loop and renews the claim.
  "Clear -> end": "[TimeoutCheck(renew) || (strikerOnBall && !TimeoutCheck(strikerClaim)) || (supporterOnBall && !TimeoutCheck(supporterClaim)) || !theBallPercept.ballFound || (theBallPercept.fieldX > -7) || theInertialSensor.fallen || !gameState.playing]"
  "(Play|NoPlay) -> (Play|NoPlay)": "[!gameState.gameOver]"
  # Each mate's messages, whoever they are addressed to.
  "choice -> StrikerClaims": "inform(striker, _, mine)/strikerOnBall = true; TimeoutAction.strikerClaim.1000"
  "choice -> StrikerFrees": "inform(striker, _, free)/strikerOnBall = false"
  "choice -> SupporterClaims": "inform(supporter, _, mine)/supporterOnBall = true; TimeoutAction.supporterClaim.1000"
  "choice -> SupporterFrees": "inform(supporter, _, free)/supporterOnBall = false"
  "choice -> Over": "[gameState.gameOver]"
  "Hear -> Hear": "[!gameState.gameOver]"

activities:
  Clear: WalkToBall
  Guard: GuardGoal
  StrikerClaims: Hold
  StrikerFrees: Hold
  SupporterClaims: Hold
  SupporterFrees: Hold
  Over: Hold
