variables:
  x: int
  x: bool
  y: {type: int, type: bool}
transitions:
  "b -> c": "[x > 0]"
  "b -> c": "[x > 1]"
variables: {}
