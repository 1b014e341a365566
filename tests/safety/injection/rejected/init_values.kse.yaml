variables:
  i: {type: int, init: "1; system(\"x\")"}
  d: {type: double, init: "1e5; x"}
  b: {type: bool, init: "true || system(\"x\")"}
  t: {type: "int; system", init: 1}
