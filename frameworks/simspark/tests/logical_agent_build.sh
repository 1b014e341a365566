#!/bin/bash
# `kse build --framework simspark models/LogicalAgent`, build the generated project with CMake, and
# run its agent against the stand-in program: it must find, turn to and reach the ball.
# Usage: logical_agent_build.sh KSE STANDIN SOURCE_DIR WORK_DIR [SANITIZE]
set -euo pipefail
kse=$1
standin=$2
source_dir=$3
work=$4
sanitize=${5:-}
here=$(cd "$(dirname "$0")" && pwd)
rm -rf "$work"
mkdir -p "$work"
"$kse" build --framework simspark -o "$work/out" "$source_dir/models/LogicalAgent"
flags=()
if [[ -n $sanitize ]]; then
  flags+=("-DCMAKE_CXX_FLAGS=-fsanitize=$sanitize -fno-omit-frame-pointer"
          "-DCMAKE_EXE_LINKER_FLAGS=-fsanitize=$sanitize")
fi
generator=()
command -v ninja > /dev/null && generator=(-G Ninja)
cmake -S "$work/out" -B "$work/out/build" "${generator[@]}" "${flags[@]}" > "$work/configure.log"
cmake --build "$work/out/build" -j 2 > "$work/build.log" || { cat "$work/build.log"; exit 1; }
bash "$here/agent_vs_standin.sh" "$standin" "$work/out/build/simspark_agent" --beam -3,1,40
