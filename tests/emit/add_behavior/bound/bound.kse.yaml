# Every activity bound to the user's code beside the model (bound_activities.cc): no skeleton in OUT.
framework: console
activities:
  a: {call: "mine::A"}
  b: {call: "mine::B"}
