name: escape
description: a profile whose glue file names try to leave the output folder
glue:
  files:
    "../escaped.cc": "// $behavior$"
    "/tmp/kse-escaped.cc": "// $behavior$"
    "sub/../../escaped2.cc": "// $behavior$"
