# model: wumpie
variables:
  gold: bool
  glitter: bool
  gold: int
transitions:
  "choice -> grab": "[glitter]"
  "Move/choice -> grab": "[glitter && !gold]"
  "choice -> grab": "[gold]"
