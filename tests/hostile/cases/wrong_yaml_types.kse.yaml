framework: [console]
variables:
  a: [int]
  b: {type: [int]}
  c: {type: int, init: [1]}
  d: {type: int, doc: {x: 1}}
  e: 42
  f: ~
events: 3
transitions:
  "b -> c": {expression: "[x]"}
activities:
  b: [move]
  c: {call: [f], header: 7}
