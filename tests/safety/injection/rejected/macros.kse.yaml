# Names that are macros where the generated C++ is compiled: predefined by g++/clang++ under
# -std=gnu++17 (unix, linux, i386 on 32-bit x86) and from the standard headers it includes.
variables:
  unix: int
  linux: bool
  i386: int
  SIZE_MAX: int
  RAND_MAX: int
  EOF: int
  assert: bool
  y: int
  getVar_y: int
  setVar_y: bool
events: [NULL_EVENT, stdout]
transitions:
  "a -> b": "[unix > 0 && linux && y > 0]/TimeoutAction.INT_MAX.5"
  "b -> end": "[TimeoutCheck(INT_MAX)]"
