#!/bin/bash
# `kse build --framework starcraft MODEL`, build the generated project with CMake alone (the behavior, its
# stand-in host and the loadable bot module MODEL.so exporting newAIModule/gameInit), and hold both the
# linked-in host and the runner loading the module with --module to the outcome limits.
# Usage: generated_bot_build.sh KSE RUNNER SOURCE_DIR WORK_DIR MODEL FRAMES "LIMITS" [SANITIZE]
#   LIMITS: -D options for check_outcome.cmake, e.g. "-DMIN_WORKERS=4 -DMAX_IDLE=24"
set -euo pipefail
kse=$1
runner=$2
source_dir=$3
work=$4
model=$5
frames=$6
read -r -a limits <<< "$7"
sanitize=${8:-}
here=$(cd "$(dirname "$0")" && pwd)
framework_dir=$source_dir/frameworks/starcraft
rm -rf "$work"
mkdir -p "$work"
"$kse" build --werror --framework starcraft -o "$work/out" "$source_dir/models/$model" > "$work/kse.log"

flags=()
if [[ -n $sanitize ]]; then
  flags+=("-DCMAKE_CXX_FLAGS=-fsanitize=$sanitize -fno-omit-frame-pointer -fno-sanitize-recover=all"
          "-DCMAKE_EXE_LINKER_FLAGS=-fsanitize=$sanitize" "-DCMAKE_SHARED_LINKER_FLAGS=-fsanitize=$sanitize"
          "-DCMAKE_MODULE_LINKER_FLAGS=-fsanitize=$sanitize")
fi
generator=()
command -v ninja > /dev/null && generator=(-G Ninja)

# 1. The generated project as kse writes it, nothing else: the behavior library, the stand-in host with the
#    bot linked in, and the loadable module MODEL.so (profile build.module) exporting newAIModule/gameInit.
cmake -S "$work/out" -B "$work/out/build" "${generator[@]}" "${flags[@]}" > "$work/configure.log"
cmake --build "$work/out/build" -j 2 > "$work/build.log" || { cat "$work/build.log"; exit 1; }
module=$work/out/build/$model.so
[[ -f $module ]] || { echo "the generated project built no module $module"; ls "$work/out/build"; exit 1; }
# The symbol list is read whole first: `nm | grep -q` under pipefail fails when grep stops reading early
# and nm dies of SIGPIPE, which a larger module made happen.
exported=$(nm -D --defined-only "$module")
for symbol in newAIModule gameInit; do
  grep -qw "$symbol" <<<"$exported" || { echo "$module does not export $symbol"; exit 1; }
done
cmake -DPROGRAM="$work/out/build/bwapi_standin_host" "-DARGS=--frames|$frames|--quiet" "${limits[@]}" \
  -P "$here/check_outcome.cmake"

# 2. That module, loaded by the runner through newAIModule and gameInit as BWAPI 4.x hosts load a bot.
cmake -DPROGRAM="$runner" "-DARGS=--module|$module|--frames|$frames|--quiet" \
  "${limits[@]}" -P "$here/check_outcome.cmake"
