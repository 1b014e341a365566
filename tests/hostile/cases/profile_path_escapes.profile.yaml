name: m
description: glue and build paths that would leave the output or framework folder
glue:
  files:
    "../escape.cc": "x"
    "/etc/passwd": "x"
    "a/../../b.cc": "x"
    "a//b.cc": "x"
    "./c.cc": "x"
    "d\\e.cc": "x"
    "ok/f.cc": "$behavior$ $unknown$ $"
build:
  include_dirs: ["..", "/usr/include", "inc/../.."]
  sources: ["src/../../x.cc"]
  host: {name: "a; b", sources: ["../host.cc"]}
includes: ["ok.h", "\"x.h\"\n#include <evil>", "<unbalanced", ""]
