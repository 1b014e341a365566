# model: wumpie
variables:
  gold: {type: bool
transitions:
  "choice -> grab": "[gold]"
