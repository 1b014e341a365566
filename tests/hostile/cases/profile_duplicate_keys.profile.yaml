name: m
description: d
name: n
types:
  T: {}
  T: {}
