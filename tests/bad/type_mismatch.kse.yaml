# model: wumpie
variables:
  glitter: bool
  posX: int
  speed: double
transitions:
  "choice -> grab": "[posX == glitter]"
  "choice -> climb": "[posX + 1]"
  "choice -> shoot": "/posX = speed"
  "choice -> forward": "/glitter += 1"
  "choice -> turnLeft": "[glitter && posX]"
