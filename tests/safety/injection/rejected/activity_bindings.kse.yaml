activities:
  a: {call: "f(); system(\"x\")"}
  b: {call: "ns::F", header: "x.h\"\n#include <cstdlib>"}
  c: {call: "ns::G", header: "../../etc/passwd"}
  d: {call: "ns::H", header: "/abs/h.h"}
