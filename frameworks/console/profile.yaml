# The console profile: runs any model from stdin or a scenario file and prints the active
# configuration after every step. It needs nothing but the kse runtime: the whole host program is
# glue (console_main.cc.in beside this file), generated into the output folder, so this profile and
# its template are also compiled into `kse` itself.
name: console
description: run any model from stdin or a scenario file, printing the active configuration per step
glue:
  entry: "int main(int argc, char** argv) in console_main.cc (generated)"
  files:
    console_main.cc: {template: console_main.cc.in}

build:
  host:
    name: console
    sources: [console_main.cc]
