# Every string below ends up in generated C++: as an escaped literal or a one-line comment.
framework: console
variables:
  note: {type: string, init: "a\"; system(\"x\"); //", doc: "*/ system(\"x\"); /*\n#include <kse_injected.h>\nint evil = std::system(\"x\");"}
  trigraph: {type: string, init: "??/\n??= ??' \\", doc: "ends in a line splice \\"}
  look: {type: string, init: "ʀᴇᴛᴜʀɴ — \u202e \u0000 end", doc: "line\u2028separator, \u202e reversed \u2066 isolate, \r carriage return ??/"}
  count: {type: int, init: 0, doc: "$behavior$ $$ $ not a placeholder"}
  # The setter's own parameter is called `value`: setVar_value must still set the member.
  value: {type: int, init: 0}
  # Names near the reserved ones that are fine: a macro's name in another case, prefixes of generated names.
  size_max: int
  kTimer_x: bool
  Act_seek: bool
events:
  hit: {doc: "\n#define count 42"}
transitions:
  "start -> seek": "/note = \"*/ */ /* \\\" \\\\\"; count = 1"
  "seek -> kick": "hit[note != \"\\n#include <kse_injected.h>\\n\" && count < 3]/count += 1; trigraph = \"??/\""
  "kick -> end": "[count >= 3]"
activities:
  seek:
  kick:
