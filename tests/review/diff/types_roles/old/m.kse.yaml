# The base model of the kse diff tests: each case under tests/review/diff/ changes one thing of it.
framework: console

types:
  Counter:
    cpp: m::Counter
    header: m.h
    doc: counts the steps
    methods:
      Value: "int () const"
  Gauge:
    cpp: m::Gauge
    header: m.h

roles:
  left: 1
  right: 2

variables:
  speed: {type: int, init: 1, doc: "how fast to go"}
  blocked: {type: bool, init: false, doc: "a wall is ahead"}
  tired: {type: bool, init: false, doc: "time to rest"}

events:
  bump:
  hit: {fields: {strength: double}}

transitions:
  "start -> init": ""
  "init -> Loop+": "/speed = 1"
  "Loop+ -> end": ""
  "start -> sense": ""
  "sense -> Act": ""
  "Act -> end": ""
  "start -> choice": ""
  "choice -> go": "[!blocked && !tired]"
  "choice -> turn": "[blocked]/speed = 0"
  "choice -> rest": ""
  "rest -> end": ""
  "turn -> end": ""
  "go -> end": ""
  "start -> Loop": ""
  "Loop -> Loop": "[!tired]"
  "Loop -> end": "bump"

activities:
  init:
  sense: {call: "m::Sense", header: "m.h"}
  go: {call: "m::Go", header: "m.h"}
  turn:
  rest:
