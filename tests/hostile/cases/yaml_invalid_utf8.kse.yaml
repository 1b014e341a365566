variables:
  xÿ: int
transitions:
  "b -> c": "[x > 0]/x = \"þ\""
