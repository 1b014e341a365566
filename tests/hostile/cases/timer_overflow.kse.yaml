transitions:
  "start -> b": "/TimeoutAction.t.2147483647"
  "b -> c": "[TimeoutCheck(t)]/TimeoutAction.t.2147483648"
  "c -> end": "[TimeoutCheck(t)]/TimeoutAction.u.99999999999999999999999999999"
  "b -> c #2": "/TimeoutAction.v.0"
  "a/start -> b": "/TimeoutAction.w.-1"
