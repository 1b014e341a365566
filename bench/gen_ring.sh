#!/usr/bin/env bash
# gen_ring.sh N DIR: writes W2's ring of N states (docs/benchmarks.md) as DIR/w2_N.live and DIR/w2_N.kse.yaml.
# Liveness has no flat cycle: the ring is `Loop~` over the sequence S0 . ... . S(N-1), so the
# last `next` goes S(N-1) -> end and the eventless loop re-enters Loop at S0 in the same step.
set -euo pipefail
n=$1
dir=$2
name=w2_$n
mkdir -p "$dir"
{
  echo "# W2 of docs/benchmarks.md: a ring of $n states (written by bench/gen_ring.sh)."
  echo "$name = Loop~"
  printf 'Loop = S0'
  for ((i = 1; i < n; i++)); do printf '.S%d' "$i"; done
  echo
} >"$dir/$name.live"
{
  echo "# W2 ring of $n states (written by bench/gen_ring.sh): S_i --next--> S_(i+1 mod N)."
  echo "framework: console"
  echo "events:"
  echo "  - next"
  echo "transitions:"
  echo "  \"$name/start -> Loop\": \"\""
  echo "  \"Loop -> Loop\": \"\""
  echo "  \"Loop/start -> S0\": \"\""
  for ((i = 0; i + 1 < n; i++)); do echo "  \"S$i -> S$((i + 1))\": \"next\""; done
  echo "  \"S$((n - 1)) -> end\": \"next\""
  echo "activities:"
  for ((i = 0; i < n; i++)); do echo "  S$i: {call: \"bench::Nothing\", header: \"bench_nothing.h\"}"; done
} >"$dir/$name.kse.yaml"
