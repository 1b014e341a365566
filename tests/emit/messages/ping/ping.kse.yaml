# ping: serves a ball to `right` three times, each time after a noise message pong must ignore,
# waits for each ball to come back, then broadcasts `stop`. Two roles, as in pong.kse.yaml.
framework: console

variables:
  returns: {type: int, init: 0, doc: "balls that came back"}

events: [inform]
roles: {left: 1, right: 2}

transitions:
  "start -> rally": ""
  "rally -> rally": "[returns < 3]"
  "rally -> end": "[returns >= 3]/send inform(_, stop)"
  "start -> serve": "/send inform(right, noise); send inform(right, \"ball\")"
  # Only the answer of `right` to us counts; the same content from anybody else does not.
  "serve -> back": "inform(right, left, back)/returns += 1"
  "back -> end": ""

activities:
  serve:
  back:
