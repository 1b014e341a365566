# Reordered keys, other comments, other spacing: the same statechart.
activities:
  rest:
  turn:
  go: {header: "m.h", call: "m::Go"}
  sense: {call: "m::Sense", header: "m.h"}
  init:
transitions:
  "Loop -> end": "bump"
  "Loop -> Loop": "[(!tired)]"
  "Loop+/start -> Loop": ""
  "Act/start -> choice": ""
  "choice -> go": "[!(blocked) && ((!tired))]"
  "choice -> turn": "[ blocked ] / speed=0"
  "choice -> rest": ""
  "start -> init": ""
  "init -> Loop+": "/ speed = 1"
  "Loop+ -> end": ""
  "Loop/start -> sense": ""
  "sense -> Act": ""
  "Act -> end": ""
  "rest -> end": ""
  "turn -> end": ""
  "go -> end": ""
events:
  hit: {fields: {strength: double}}
  bump:
variables:
  tired: {type: bool, init: false, doc: "time to rest"}
  blocked: {type: bool, init: false, doc: "a wall is ahead"}
  speed: {type: int, init: 1, doc: "how fast to go"}
framework: console
