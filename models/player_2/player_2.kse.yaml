# The guard of the cooperative scenario (SIMSPARK.md): stands before the own goal between its
# centre and the ball, and clears the ball itself when it comes within 6 m of the goal line and
# no team mate has claimed it (saying "mine" while it does).
# Runs with LogicalAgent (the striker) and player_1 (the supporter): frameworks/simspark/tools/team.sh.
framework: simspark

transitions:
  "(Play|NoPlay)/choice -> Play": "[gameState.playing]"
  "(Play|NoPlay)/choice -> NoPlay": ""
  "NoPlay -> end": "[gameState.playing]"
  "[StandUp]/choice -> StandUp": "[theInertialSensor.fallen]"
  "[StandUp]/choice -> end": ""
  "StandUp -> end": "[!theInertialSensor.fallen]"
  "choice -> Clear": "[theBallPercept.ballFound && theBallPercept.selfLocalized && (theBallPercept.fieldX < -9) && !teamState.mateClaimed]"
  "choice -> Guard": ""
  "Guard -> end": "[theInertialSensor.fallen || !gameState.playing || (theBallPercept.ballFound && theBallPercept.selfLocalized && (theBallPercept.fieldX < -9) && !teamState.mateClaimed)]"
  "Clear -> end": "[!theBallPercept.ballFound || (theBallPercept.fieldX > -7) || teamState.mateClaimed || theInertialSensor.fallen || !gameState.playing]"
  "(Play|NoPlay) -> (Play|NoPlay)": "[!gameState.gameOver]"

activities:
  Clear: ClaimBall
  Guard: GuardGoal
