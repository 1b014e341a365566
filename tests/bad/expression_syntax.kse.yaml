# model: wumpie
variables:
  glitter: bool
  gold: bool
transitions:
  "choice -> grab": "[glitter &&]/gold = true"
  "choice -> climb": "[gold] climb"
  "choice -> shoot": "[gold $ glitter]"
