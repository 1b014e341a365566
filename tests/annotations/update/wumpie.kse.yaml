# Warnings only: `kse check --werror` must turn them into errors and fail.
variables:
  glitter: bool
  gold: bool
transitions:
  "choice -> grab": "[glitter && !gold]/gold = true"
  "choice -> climb": "[gold]"
  "choice -> percept": ""
