# Identifiers C++ reserves or kse's generated code uses: rejected when C++ is generated.
variables:
  _Bar: int
  x__y: bool
  delete: int
  errno: int
  bb: int
events: [new, __e]
transitions:
  "a -> b": "/TimeoutAction.__t.5"
  "b -> end": "[TimeoutCheck(__t)]"
