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
  "(play|NoPlay)/start -> choice": ""  # 0.2.1 -> 0.2.2
  "choice -> play": ""                 # 0.2.2 -> 0.2.3
  "choice -> NoPlay": ""               # 0.2.2 -> 0.2.4
  "NoPlay -> end": ""                  # 0.2.4 -> 0.2.5
  "play -> end": ""                    # 0.2.3 -> 0.2.5
  "play/start -> choice": ""           # 0.2.3.1 -> 0.2.3.2
  "choice -> SitDown": ""              # 0.2.3.2 -> 0.2.3.3
  "choice -> Scan": ""                 # 0.2.3.2 -> 0.2.3.4
  "Scan -> end": ""                    # 0.2.3.4 -> 0.2.3.5
  "SitDown -> end": ""                 # 0.2.3.3 -> 0.2.3.5

# activities come later

activities:
  NoPlay:
  SitDown:
  Scan:
