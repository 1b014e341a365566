# model: wumpie
variables:
  glitter: bool
  bump: bool
  done: bool
transitions:
  "choice -> Play": "[!done]"
  "choice -> NoPlay": "[done && false]"
  "choice -> forward": "[!bump]"
  "choice -> turnLeft": "[bump]"
  "choice -> turnRight": "[bump && glitter]"
  "choice -> grab": "[glitter]"
  "choice -> shoot": "[glitter]"
  "choice -> climb": "[glitter]"
  "(Play|NoPlay) -> end": "[done]"
