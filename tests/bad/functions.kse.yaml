# model: wumpie
variables:
  glitter: bool
transitions:
  "choice -> grab": "[Ready() && glitter]"
  "choice -> climb": "/world.Climb(1)"
