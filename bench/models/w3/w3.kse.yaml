# W3 of docs/benchmarks.md: one tick moves each of the four regions A -> B -> C -> A.
framework: console
events:
  - tick
transitions:
  "start -> Cycle~||Cycle~||Cycle~||Cycle~": ""
  "Cycle~||Cycle~||Cycle~||Cycle~ -> end": ""
  "region1/start -> Cycle~": ""
  "region1/Cycle~ -> end": ""
  "region2/start -> Cycle~": ""
  "region2/Cycle~ -> end": ""
  "region3/start -> Cycle~": ""
  "region3/Cycle~ -> end": ""
  "region4/start -> Cycle~": ""
  "region4/Cycle~ -> end": ""
  "region1/Cycle~/Cycle/start -> A": ""
  "region1/Cycle~/Cycle/A -> B": "tick"
  "region1/Cycle~/Cycle/B -> C": "tick"
  "region1/Cycle~/Cycle/C -> end": "tick"
  "region1/Cycle~/start -> Cycle": ""
  "region1/Cycle~/Cycle -> Cycle": ""
  "region2/Cycle~/Cycle/start -> A": ""
  "region2/Cycle~/Cycle/A -> B": "tick"
  "region2/Cycle~/Cycle/B -> C": "tick"
  "region2/Cycle~/Cycle/C -> end": "tick"
  "region2/Cycle~/start -> Cycle": ""
  "region2/Cycle~/Cycle -> Cycle": ""
  "region3/Cycle~/Cycle/start -> A": ""
  "region3/Cycle~/Cycle/A -> B": "tick"
  "region3/Cycle~/Cycle/B -> C": "tick"
  "region3/Cycle~/Cycle/C -> end": "tick"
  "region3/Cycle~/start -> Cycle": ""
  "region3/Cycle~/Cycle -> Cycle": ""
  "region4/Cycle~/Cycle/start -> A": ""
  "region4/Cycle~/Cycle/A -> B": "tick"
  "region4/Cycle~/Cycle/B -> C": "tick"
  "region4/Cycle~/Cycle/C -> end": "tick"
  "region4/Cycle~/start -> Cycle": ""
  "region4/Cycle~/Cycle -> Cycle": ""
activities:
  A: {call: "bench::Nothing", header: "bench_nothing.h"}
  B: {call: "bench::Nothing", header: "bench_nothing.h"}
  C: {call: "bench::Nothing", header: "bench_nothing.h"}
