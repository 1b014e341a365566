name: m
descripton: typo
instances:
  w: {tpye: int, storage: referense}
types:
  T: {cpp: "ns::T", membres: {x: int}}
functions:
  f: {return: bool}
naming: {header_sufix: .h}
optoins: {line_directives: true}
