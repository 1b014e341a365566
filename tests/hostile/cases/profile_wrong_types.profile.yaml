name: [m]
description: {a: b}
includes: "not a list"
instances: [a, b]
types:
  T: [x]
  int: {}
constants:
  K: "no mapping"
functions:
  f: {params: "int", returns: [bool]}
activities:
  a: [x]
glue: "text"
build: {packages: "p", host: [x]}
naming: {reserved: 3, header_suffix: h}
options: {line_directives: maybe}
