# Names that are not identifiers: rejected when the file is read.
variables:
  "a; system(\"x\")": int
  "\u0445": int
  "*/x": int
events: ["e\n#include <x>", "??/"]
