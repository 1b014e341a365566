# Names `kse build` used to reject only after `kse check` accepted them: a keyword, names generated
# code needs (std, main) and macros (errno, NULL) as behavior, activities, variable and timer names.
variables:
  Blackboard: int
  _x: bool
transitions:
  "class -> std": "/TimeoutAction.int.5"
  "std -> errno": "[TimeoutCheck(int)]"
