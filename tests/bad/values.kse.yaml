# model: wumpie
variables:
  posX: {type: int, init: lots}
  posY: {type: int, init: 99999999999}
  arrow: {type: bool, init: yes}
  percept: Percept
  raise: bool
  2x: int
