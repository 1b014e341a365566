# Unknown tags are errors at the tag; the YAML core tags are accepted and change nothing.
variables:
  x: !custom int
  y: !!str int
  z: {type: !<tag:example.com,2024:t> bool, init: !!bool true}
events: !events
  - go
transitions:
  "b -> c": !!str "[x > 0]"
