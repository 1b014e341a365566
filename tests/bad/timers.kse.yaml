# model: behavior
variables:
  done: bool
transitions:
  "start -> (play|NoPlay)": "/TimeoutAction.behaviour.250"
  "(play|NoPlay) -> (play|NoPlay)": "[TimeoutCheck(behavior) && !done]/TimeoutAction.behaviour.250"
  "(play|NoPlay) -> end": "[TimeoutCheck(done, 2)]"
  "choice -> SitDown": "/TimeoutAction.t.99999999999"
