#!/usr/bin/env bash
# w4_compile.sh BUILD_DIR: W4 of docs/benchmarks.md. Compiles the generated W2 code (w2_N_behavior.cc, written
# by the kse_bench build into BUILD_DIR/bench/gen) for N = 100 and 1000 with g++ -O2, and prints
#   ROW|W4 compile N=...|<cpu s>|<peak MiB>
# from /usr/bin/time -v (user + system CPU seconds, maximum resident set size).
set -euo pipefail
build=${1:?usage: w4_compile.sh BUILD_DIR}
src=$(cd "$(dirname "$0")/.." && pwd)
cxx=${CXX:-g++}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
for n in 100 1000; do
  gen=$build/bench/gen/w2_$n
  [[ -f $gen/w2_${n}_behavior.cc ]] || { echo "w4_compile.sh: no $gen/w2_${n}_behavior.cc (build kse_bench first)" >&2; exit 1; }
  /usr/bin/time -v "$cxx" -std=c++17 -O2 -I"$gen" -I"$src/bench/models" -I"$src/runtime/include" \
    -c "$gen/w2_${n}_behavior.cc" -o "$tmp/w2_$n.o" 2>"$tmp/time_$n.txt"
  user=$(sed -n 's/^\tUser time (seconds): //p' "$tmp/time_$n.txt")
  sys=$(sed -n 's/^\tSystem time (seconds): //p' "$tmp/time_$n.txt")
  kib=$(sed -n 's/^\tMaximum resident set size (kbytes): //p' "$tmp/time_$n.txt")
  cpu=$(awk -v u="$user" -v s="$sys" 'BEGIN { printf "%.2f", u + s }')
  mib=$(awk -v k="$kib" 'BEGIN { printf "%.0f", k / 1024 }')
  echo "ROW|W4 compile N=$n|$cpu|$mib"
done
