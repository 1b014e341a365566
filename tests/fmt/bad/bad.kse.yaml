framework: console
transitions:
  "a -> b": [x]
