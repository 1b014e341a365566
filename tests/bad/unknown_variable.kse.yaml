# model: wumpie
variables:
  glitter: bool
  gold: bool
transitions:
  "choice -> grab": "[glitr && !gold]/gold = true"
  "choice -> climb": "[gold && atHome]"
