

# About this file: comments in odd places.

# this comment belongs to activities
activities:
    # first activity
    forward:   # inline after an empty binding
    climb: {call: "odd::Climb",   # inside a flow mapping
            header: "odd/climb.h"}
# column-1 comment between two activities
    turnLeft:
# last comment of activities, at column 1

transitions:   # inline on the section key
    # the section's own header

    # goes with Move/choice -> climb
    "choice -> climb": "[done]"     
    "choice -> forward": |
      [!done && x > 1]   

      /x = 0
    "choice -> turnLeft": '' # single quoted
      # a deeper comment stays with the entry above
    "stale -> key": ""   # names no transition: stays after its predecessor



    "start -> init": "/x = 0"
    "init -> (Play|NoPlay)+": ""
variables:
  x: {type: int, init: 0, doc: "a # that is not a comment"}   # but this is
  done: bool
framework: console   # the default
events:
  - bump    # a list item's comment
# trailing comment one
   # trailing comment two, indented
