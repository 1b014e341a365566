# model: wumpie
transitions:
  "start -> choice": ""
  "choice -> grap": ""
  "Move/choice -> percept": ""
  "choice to grab": ""
  "choice -> grab #2": ""
