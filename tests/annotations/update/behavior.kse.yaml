# My half-written annotations: kse scaffold --update must keep every line of this file.
framework: console
variables:
  done: {type: bool, init: false}   # set by the host

transitions:
  # the throttled main loop
  "start -> (play|NoPlay)": "/TimeoutAction.behavior.250"
  "(play|NoPlay) -> (play|NoPlay)": "[TimeoutCheck(behavior) && !done]/TimeoutAction.behavior.250"
  "(play|NoPlay) -> end": "[done]"
  "play -> gone": ""   # stale: kept, and reported

# activities come later
