framwork: console
variabels:
  x: int
variables:
  y: {tpye: int, innit: 0}
events:
  hit: {feilds: {n: int}}
activities:
  b: {cal: "ns::F", headr: "f.h"}
