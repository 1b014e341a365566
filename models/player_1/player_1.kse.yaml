# The supporter of the cooperative scenario (SIMSPARK.md): stays 2 m behind the ball on the own
# goal's side, and goes for the ball itself when it is near and no team mate has claimed it
# (a team mate claims by saying "mine"; so does this player while it attacks).
# Runs with LogicalAgent (the striker) and player_2 (the guard): frameworks/simspark/tools/team.sh.
framework: simspark

transitions:
  "(Play|NoPlay)/choice -> Play": "[gameState.playing]"
  "(Play|NoPlay)/choice -> NoPlay": ""
  "NoPlay -> end": "[gameState.playing]"
  "[StandUp]/choice -> StandUp": "[theInertialSensor.fallen]"
  "[StandUp]/choice -> end": ""
  "StandUp -> end": "[!theInertialSensor.fallen]"
  "choice -> Attack": "[theBallPercept.ballFound && (theBallPercept.distance < 1.5) && !teamState.mateClaimed]"
  "choice -> Support": "[theBallPercept.ballFound]"
  "choice -> Search": ""
  "Search -> end": "[theBallPercept.ballFound || theInertialSensor.fallen || !gameState.playing]"
  "Support -> end": "[!theBallPercept.ballFound || theInertialSensor.fallen || !gameState.playing || ((theBallPercept.distance < 1.5) && !teamState.mateClaimed)]"
  "Attack -> end": "[teamState.mateClaimed || !theBallPercept.ballFound || theInertialSensor.fallen || !gameState.playing]"
  "(Play|NoPlay) -> (Play|NoPlay)": "[!gameState.gameOver]"

activities:
  Attack: ClaimBall
  Support: SupportBall
  Search: SearchBall
