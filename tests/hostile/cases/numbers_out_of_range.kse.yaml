variables:
  i1: {type: int, init: 2147483648}
  i2: {type: int, init: -2147483649}
  i3: {type: int, init: 99999999999999999999999999}
  i4: {type: int, init: 0x10}
  d1: {type: double, init: 1e999}
  d2: {type: double, init: -1e999}
  d3: {type: double, init: nan}
  d4: {type: double, init: .inf}
  d5: {type: double, init: 1e-999}
transitions:
  "b -> c": "[i1 > 99999999999999999999]"
  "c -> end": "[d1 > 1e999]"
  "start -> b": "[d1 < -9223372036854775809]"
