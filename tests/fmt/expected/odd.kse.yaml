# About this file: comments in odd places.

framework: console   # the default

variables:
  x: {type: int, init: 0, doc: "a # that is not a comment"}   # but this is
  done: bool

events:
  - bump    # a list item's comment
# trailing comment one
   # trailing comment two, indented

transitions:   # inline on the section key
  # the section's own header

  "start -> init": "/x = 0"
  "init -> (Play|NoPlay)+": ""
  "choice -> forward": |
    [!done && x > 1]   

    /x = 0
  "choice -> turnLeft": '' # single quoted
    # a deeper comment stays with the entry above
  "stale -> key": ""   # names no transition: stays after its predecessor
  # goes with Move/choice -> climb
  "choice -> climb": "[done]"

# this comment belongs to activities
activities:
  # first activity
  forward:   # inline after an empty binding
  climb: {call: "odd::Climb",   # inside a flow mapping
          header: "odd/climb.h"}
# column-1 comment between two activities
  turnLeft:
# last comment of activities, at column 1
