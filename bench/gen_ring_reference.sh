#!/usr/bin/env bash
# gen_ring_reference.sh N FILE: writes W2's hand-written-style switch reference for a ring of N states
# (one case per state, as one would write it by hand) into the header FILE, namespace ref_w2_N.
set -euo pipefail
n=$1
file=$2
mkdir -p "$(dirname "$file")"
{
  echo "// W2 switch reference, ring of $n states (written by bench/gen_ring_reference.sh)."
  echo "#pragma once"
  echo "namespace ref_w2_$n {"
  echo "enum Event { kNext };"
  echo "struct Ring {"
  echo "  int state = 0;"
  echo "  void Dispatch(Event e) {"
  echo "    switch (state) {"
  for ((i = 0; i < n; i++)); do
    echo "      case $i: if (e == kNext) state = $(((i + 1) % n)); break;"
  done
  echo "      default: break;"
  echo "    }"
  echo "  }"
  echo "};"
  echo "}  // namespace ref_w2_$n"
} >"$file"
