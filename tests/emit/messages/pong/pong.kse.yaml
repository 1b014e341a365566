# pong: returns every ball `left` sends it, counts noise from anybody, and notes a broadcast stop.
# Its choice waits for a message on purpose: `kse check` warns that it may stall and that
# `answer -> answer` has no guard (each round ends only when a message came).
framework: console

variables:
  hits: {type: int, init: 0, doc: "balls returned"}
  noises: {type: int, init: 0, doc: "noise messages seen"}
  stopped: {type: bool, init: false, doc: "left said stop"}

events: [inform]
roles: {left: 1, right: 2}

transitions:
  "start -> answer": ""
  "answer -> answer": ""
  "start -> choice": ""
  "choice -> hit": "inform(left, right, ball)/send inform(left, back); hits += 1"
  "choice -> skip": "inform(_, _, noise)/noises += 1"
  "choice -> halt": "inform(left, _, stop)/stopped = true"
  "hit -> end": ""
  "skip -> end": ""
  "halt -> end": ""

activities:
  hit:
  skip:
  halt:
