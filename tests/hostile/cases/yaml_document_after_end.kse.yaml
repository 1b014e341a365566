variables:
  x: int
...
transitions:
  "b -> c": "[x > 0]"
