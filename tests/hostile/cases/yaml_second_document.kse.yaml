# The guard is in a second document: yaml-cpp's Load() reads only the first, so kse built the
# model unguarded. Both the `---` start and a bare document after `...` are errors.
variables:
  x: int
---
transitions:
  "b -> c": "[x > 0]"
