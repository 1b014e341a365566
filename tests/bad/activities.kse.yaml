# model: wumpie
activities:
  grabb: Grab
  climb: {call: "a; system(x)"}
  shoot: {call: hunter::Shoot, header: ../../etc/passwd}
  forward: [GoForward]
  turnLeft: {cal: hunter::TurnLeft}
