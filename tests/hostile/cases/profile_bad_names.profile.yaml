name: m
description: names that would become C++ identifiers
instances:
  _Foo: {type: int}
  __x: {type: int}
  class: {type: int}
  main: {type: int}
  "a; system(\"x\")": {type: int}
types:
  "T*/": {}
constants:
  "K\n#include": {type: int}
functions:
  "f??/": {}
events:
  "e\u0430": {}
activities:
  "x y": "run();"
