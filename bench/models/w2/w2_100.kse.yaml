# W2 ring of 100 states (written by bench/gen_ring.sh): S_i --next--> S_(i+1 mod N).
framework: console
events:
  - next
transitions:
  "w2_100/start -> Loop": ""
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
  "S9 -> S10": "next"
  "S10 -> S11": "next"
  "S11 -> S12": "next"
  "S12 -> S13": "next"
  "S13 -> S14": "next"
  "S14 -> S15": "next"
  "S15 -> S16": "next"
  "S16 -> S17": "next"
  "S17 -> S18": "next"
  "S18 -> S19": "next"
  "S19 -> S20": "next"
  "S20 -> S21": "next"
  "S21 -> S22": "next"
  "S22 -> S23": "next"
  "S23 -> S24": "next"
  "S24 -> S25": "next"
  "S25 -> S26": "next"
  "S26 -> S27": "next"
  "S27 -> S28": "next"
  "S28 -> S29": "next"
  "S29 -> S30": "next"
  "S30 -> S31": "next"
  "S31 -> S32": "next"
  "S32 -> S33": "next"
  "S33 -> S34": "next"
  "S34 -> S35": "next"
  "S35 -> S36": "next"
  "S36 -> S37": "next"
  "S37 -> S38": "next"
  "S38 -> S39": "next"
  "S39 -> S40": "next"
  "S40 -> S41": "next"
  "S41 -> S42": "next"
  "S42 -> S43": "next"
  "S43 -> S44": "next"
  "S44 -> S45": "next"
  "S45 -> S46": "next"
  "S46 -> S47": "next"
  "S47 -> S48": "next"
  "S48 -> S49": "next"
  "S49 -> S50": "next"
  "S50 -> S51": "next"
  "S51 -> S52": "next"
  "S52 -> S53": "next"
  "S53 -> S54": "next"
  "S54 -> S55": "next"
  "S55 -> S56": "next"
  "S56 -> S57": "next"
  "S57 -> S58": "next"
  "S58 -> S59": "next"
  "S59 -> S60": "next"
  "S60 -> S61": "next"
  "S61 -> S62": "next"
  "S62 -> S63": "next"
  "S63 -> S64": "next"
  "S64 -> S65": "next"
  "S65 -> S66": "next"
  "S66 -> S67": "next"
  "S67 -> S68": "next"
  "S68 -> S69": "next"
  "S69 -> S70": "next"
  "S70 -> S71": "next"
  "S71 -> S72": "next"
  "S72 -> S73": "next"
  "S73 -> S74": "next"
  "S74 -> S75": "next"
  "S75 -> S76": "next"
  "S76 -> S77": "next"
  "S77 -> S78": "next"
  "S78 -> S79": "next"
  "S79 -> S80": "next"
  "S80 -> S81": "next"
  "S81 -> S82": "next"
  "S82 -> S83": "next"
  "S83 -> S84": "next"
  "S84 -> S85": "next"
  "S85 -> S86": "next"
  "S86 -> S87": "next"
  "S87 -> S88": "next"
  "S88 -> S89": "next"
  "S89 -> S90": "next"
  "S90 -> S91": "next"
  "S91 -> S92": "next"
  "S92 -> S93": "next"
  "S93 -> S94": "next"
  "S94 -> S95": "next"
  "S95 -> S96": "next"
  "S96 -> S97": "next"
  "S97 -> S98": "next"
  "S98 -> S99": "next"
  "S99 -> end": "next"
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
  S10: {call: "bench::Nothing", header: "bench_nothing.h"}
  S11: {call: "bench::Nothing", header: "bench_nothing.h"}
  S12: {call: "bench::Nothing", header: "bench_nothing.h"}
  S13: {call: "bench::Nothing", header: "bench_nothing.h"}
  S14: {call: "bench::Nothing", header: "bench_nothing.h"}
  S15: {call: "bench::Nothing", header: "bench_nothing.h"}
  S16: {call: "bench::Nothing", header: "bench_nothing.h"}
  S17: {call: "bench::Nothing", header: "bench_nothing.h"}
  S18: {call: "bench::Nothing", header: "bench_nothing.h"}
  S19: {call: "bench::Nothing", header: "bench_nothing.h"}
  S20: {call: "bench::Nothing", header: "bench_nothing.h"}
  S21: {call: "bench::Nothing", header: "bench_nothing.h"}
  S22: {call: "bench::Nothing", header: "bench_nothing.h"}
  S23: {call: "bench::Nothing", header: "bench_nothing.h"}
  S24: {call: "bench::Nothing", header: "bench_nothing.h"}
  S25: {call: "bench::Nothing", header: "bench_nothing.h"}
  S26: {call: "bench::Nothing", header: "bench_nothing.h"}
  S27: {call: "bench::Nothing", header: "bench_nothing.h"}
  S28: {call: "bench::Nothing", header: "bench_nothing.h"}
  S29: {call: "bench::Nothing", header: "bench_nothing.h"}
  S30: {call: "bench::Nothing", header: "bench_nothing.h"}
  S31: {call: "bench::Nothing", header: "bench_nothing.h"}
  S32: {call: "bench::Nothing", header: "bench_nothing.h"}
  S33: {call: "bench::Nothing", header: "bench_nothing.h"}
  S34: {call: "bench::Nothing", header: "bench_nothing.h"}
  S35: {call: "bench::Nothing", header: "bench_nothing.h"}
  S36: {call: "bench::Nothing", header: "bench_nothing.h"}
  S37: {call: "bench::Nothing", header: "bench_nothing.h"}
  S38: {call: "bench::Nothing", header: "bench_nothing.h"}
  S39: {call: "bench::Nothing", header: "bench_nothing.h"}
  S40: {call: "bench::Nothing", header: "bench_nothing.h"}
  S41: {call: "bench::Nothing", header: "bench_nothing.h"}
  S42: {call: "bench::Nothing", header: "bench_nothing.h"}
  S43: {call: "bench::Nothing", header: "bench_nothing.h"}
  S44: {call: "bench::Nothing", header: "bench_nothing.h"}
  S45: {call: "bench::Nothing", header: "bench_nothing.h"}
  S46: {call: "bench::Nothing", header: "bench_nothing.h"}
  S47: {call: "bench::Nothing", header: "bench_nothing.h"}
  S48: {call: "bench::Nothing", header: "bench_nothing.h"}
  S49: {call: "bench::Nothing", header: "bench_nothing.h"}
  S50: {call: "bench::Nothing", header: "bench_nothing.h"}
  S51: {call: "bench::Nothing", header: "bench_nothing.h"}
  S52: {call: "bench::Nothing", header: "bench_nothing.h"}
  S53: {call: "bench::Nothing", header: "bench_nothing.h"}
  S54: {call: "bench::Nothing", header: "bench_nothing.h"}
  S55: {call: "bench::Nothing", header: "bench_nothing.h"}
  S56: {call: "bench::Nothing", header: "bench_nothing.h"}
  S57: {call: "bench::Nothing", header: "bench_nothing.h"}
  S58: {call: "bench::Nothing", header: "bench_nothing.h"}
  S59: {call: "bench::Nothing", header: "bench_nothing.h"}
  S60: {call: "bench::Nothing", header: "bench_nothing.h"}
  S61: {call: "bench::Nothing", header: "bench_nothing.h"}
  S62: {call: "bench::Nothing", header: "bench_nothing.h"}
  S63: {call: "bench::Nothing", header: "bench_nothing.h"}
  S64: {call: "bench::Nothing", header: "bench_nothing.h"}
  S65: {call: "bench::Nothing", header: "bench_nothing.h"}
  S66: {call: "bench::Nothing", header: "bench_nothing.h"}
  S67: {call: "bench::Nothing", header: "bench_nothing.h"}
  S68: {call: "bench::Nothing", header: "bench_nothing.h"}
  S69: {call: "bench::Nothing", header: "bench_nothing.h"}
  S70: {call: "bench::Nothing", header: "bench_nothing.h"}
  S71: {call: "bench::Nothing", header: "bench_nothing.h"}
  S72: {call: "bench::Nothing", header: "bench_nothing.h"}
  S73: {call: "bench::Nothing", header: "bench_nothing.h"}
  S74: {call: "bench::Nothing", header: "bench_nothing.h"}
  S75: {call: "bench::Nothing", header: "bench_nothing.h"}
  S76: {call: "bench::Nothing", header: "bench_nothing.h"}
  S77: {call: "bench::Nothing", header: "bench_nothing.h"}
  S78: {call: "bench::Nothing", header: "bench_nothing.h"}
  S79: {call: "bench::Nothing", header: "bench_nothing.h"}
  S80: {call: "bench::Nothing", header: "bench_nothing.h"}
  S81: {call: "bench::Nothing", header: "bench_nothing.h"}
  S82: {call: "bench::Nothing", header: "bench_nothing.h"}
  S83: {call: "bench::Nothing", header: "bench_nothing.h"}
  S84: {call: "bench::Nothing", header: "bench_nothing.h"}
  S85: {call: "bench::Nothing", header: "bench_nothing.h"}
  S86: {call: "bench::Nothing", header: "bench_nothing.h"}
  S87: {call: "bench::Nothing", header: "bench_nothing.h"}
  S88: {call: "bench::Nothing", header: "bench_nothing.h"}
  S89: {call: "bench::Nothing", header: "bench_nothing.h"}
  S90: {call: "bench::Nothing", header: "bench_nothing.h"}
  S91: {call: "bench::Nothing", header: "bench_nothing.h"}
  S92: {call: "bench::Nothing", header: "bench_nothing.h"}
  S93: {call: "bench::Nothing", header: "bench_nothing.h"}
  S94: {call: "bench::Nothing", header: "bench_nothing.h"}
  S95: {call: "bench::Nothing", header: "bench_nothing.h"}
  S96: {call: "bench::Nothing", header: "bench_nothing.h"}
  S97: {call: "bench::Nothing", header: "bench_nothing.h"}
  S98: {call: "bench::Nothing", header: "bench_nothing.h"}
  S99: {call: "bench::Nothing", header: "bench_nothing.h"}
