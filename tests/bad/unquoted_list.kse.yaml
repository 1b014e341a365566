# model: wumpie
variables:
  glitter: bool
transitions:
  choice -> grab: [glitter]
