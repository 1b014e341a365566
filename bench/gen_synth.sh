#!/usr/bin/env bash
# gen_synth.sh SHAPE N DIR: a synthetic model of about N states for the generator-scale figures:
#   seq     g = A0 . A1 . ... . A(N-1)                   (a long sequence)
#   choice  g = A0 | A1 | ... | A(N-1)                   (a wide choice: branch i guarded [k == i], the last the else)
#   nested  g = C0 . ... . C(N/10-1), Ci = Ai_0 . ... . Ai_8 (composites of nine leaves)
# Writes DIR/g.live and DIR/g.kse.yaml (every activity bound to bench::Nothing; other transitions unannotated).
set -euo pipefail
shape=$1
n=$2
dir=$3
mkdir -p "$dir"
live=$dir/g.live
yaml=$dir/g.kse.yaml
acts=()
case $shape in
  seq | choice)
    op=.
    [[ $shape == choice ]] && op='|'
    line="g = A0"
    acts+=(A0)
    for ((i = 1; i < n; i++)); do line+="$op""A$i"; acts+=("A$i"); done
    echo "$line" >"$live"
    ;;
  nested)
    k=$((n / 10))
    line="g = C0"
    for ((i = 1; i < k; i++)); do line+=".C$i"; done
    echo "$line" >"$live"
    for ((i = 0; i < k; i++)); do
      sub="C$i = A${i}_0"
      acts+=("A${i}_0")
      for ((j = 1; j < 9; j++)); do sub+=".A${i}_$j"; acts+=("A${i}_$j"); done
      echo "$sub" >>"$live"
    done
    ;;
  *) echo "gen_synth.sh: unknown shape $shape (seq, choice, nested)" >&2; exit 2 ;;
esac
{
  echo "framework: console"
  if [[ $shape == choice ]]; then
    # Unguarded branches would each be a dead-branch warning: give every branch but the last a guard.
    echo "variables:"
    echo "  k: int"
    echo "transitions:"
    for ((i = 0; i + 1 < n; i++)); do echo "  \"choice -> A$i\": \"[k == $i]\""; done
  fi
  echo "activities:"
  for a in "${acts[@]}"; do echo "  $a: {call: \"bench::Nothing\", header: \"bench_nothing.h\"}"; done
} >"$yaml"
