# model: wumpie
framwork: console
variables:
  gold: {type: bool, iinit: false}
transitons:
  "choice -> grab": "[gold]"
