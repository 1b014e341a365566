variables:
  x: &t {type: int, init: 1}
  y: *t
  *t : int
  ? [a, b]
  : int
  z:
    <<: *t
    doc: "merge keys are not YAML 1.2"
events:
  - &e hit
  - *e
