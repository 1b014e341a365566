# The console profile: runs any model from stdin or a scenario file and prints the active configuration.
name: console
description: run any model from stdin or a scenario file, printing the active configuration per step
