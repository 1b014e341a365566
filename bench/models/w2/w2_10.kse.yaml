# W2 ring of 10 states (written by bench/gen_ring.sh): S_i --next--> S_(i+1 mod N).
framework: console
events:
  - next
transitions:
  "w2_10/start -> Loop": ""
  "Loop -> Loop": ""
  "Loop/start -> S0": ""
  "S0 -> S1": "next"
  "S1 -> S2": "next"
  "S2 -> S3": "next"
  "S3 -> S4": "next"
  "S4 -> S5": "next"
  "S5 -> S6": "next"
  "S6 -> S7": "next"
  "S7 -> S8": "next"
  "S8 -> S9": "next"
  "S9 -> end": "next"
activities:
  S0: {call: "bench::Nothing", header: "bench_nothing.h"}
  S1: {call: "bench::Nothing", header: "bench_nothing.h"}
  S2: {call: "bench::Nothing", header: "bench_nothing.h"}
  S3: {call: "bench::Nothing", header: "bench_nothing.h"}
  S4: {call: "bench::Nothing", header: "bench_nothing.h"}
  S5: {call: "bench::Nothing", header: "bench_nothing.h"}
  S6: {call: "bench::Nothing", header: "bench_nothing.h"}
  S7: {call: "bench::Nothing", header: "bench_nothing.h"}
  S8: {call: "bench::Nothing", header: "bench_nothing.h"}
  S9: {call: "bench::Nothing", header: "bench_nothing.h"}
