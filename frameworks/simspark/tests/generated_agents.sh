#!/bin/bash
# `kse build --framework simspark` for models/LogicalAgent, models/player_1 and models/player_2,
# one CMake project over the three generated folders, then against the stand-in program:
# 1. LogicalAgent alone must find, turn to and reach the ball (agent_vs_standin.sh);
# 2. the three as a team (tools/team.sh) must split the roles: the striker at the ball, the
#    supporter about 2 m behind it, the guard before the own goal.
# Usage: generated_agents.sh KSE STANDIN SOURCE_DIR WORK_DIR [SANITIZE]
set -euo pipefail
kse=$1
standin=$2
source_dir=$3
work=$4
sanitize=${5:-}
here=$(cd "$(dirname "$0")" && pwd)
models=(LogicalAgent player_1 player_2)
rm -rf "$work"
mkdir -p "$work"
{
  echo "cmake_minimum_required(VERSION 3.18)"
  echo "project(kse_simspark_generated_agents LANGUAGES CXX)"
} > "$work/CMakeLists.txt"
for m in "${models[@]}"; do
  "$kse" build --framework simspark -o "$work/$m" "$source_dir/models/$m"
  echo "set(KSE_BEHAVIOR_TARGET ${m}_behavior)" >> "$work/CMakeLists.txt"
  echo "add_subdirectory($m)" >> "$work/CMakeLists.txt"
done
flags=()
if [[ -n $sanitize ]]; then
  flags+=("-DCMAKE_CXX_FLAGS=-fsanitize=$sanitize -fno-omit-frame-pointer"
          "-DCMAKE_EXE_LINKER_FLAGS=-fsanitize=$sanitize")
fi
generator=()
command -v ninja > /dev/null && generator=(-G Ninja)
# One translation unit per target: the framework sources are compiled three times otherwise.
cmake -S "$work" -B "$work/build" "${generator[@]}" -DCMAKE_UNITY_BUILD=ON "${flags[@]}" \
  > "$work/configure.log"
cmake --build "$work/build" -j 2 > "$work/build.log" || { cat "$work/build.log"; exit 1; }
agent() { echo "$work/build/$1/simspark_agent"; }

echo "== LogicalAgent alone"
bash "$here/agent_vs_standin.sh" "$standin" "$(agent LogicalAgent)" --beam -3,1,40

echo "== the team"
server_pid=
trap '[[ -n $server_pid ]] && kill "$server_pid" 2>/dev/null; true' EXIT
"$standin" --port-file "$work/ports" --kickoff-after 150 --cycles 2500 --cycle-ms 4 \
  --wall-timeout 40 > "$work/standin.out" 2>&1 &
server_pid=$!
for _ in $(seq 100); do
  [[ -s $work/ports ]] && break
  sleep 0.05
done
read -r port _ < "$work/ports"
timeout 50 bash "$here/../tools/team.sh" --port "$port" --stagger 0.3 -- \
  "$(agent LogicalAgent)" "$(agent player_1)" "$(agent player_2)" > "$work/team.out"
wait "$server_pid"
server_pid=
cat "$work/team.out" "$work/standin.out"
# "agent KSE N at X,Y,HEADING" lines of the stand-in, the ball at the origin unless pushed.
read -r bx by < <(sed -n 's/.*, ball \([-0-9.e]*\),\([-0-9.e]*\)$/\1 \2/p' "$work/standin.out")
pos() { sed -n "s/^agent KSE $1 at \([-0-9.e]*\),\([-0-9.e]*\),.*/\1 \2/p" "$work/standin.out"; }
check() {  # unum, min and max distance to the ball, max x (or "-")
  read -r x y < <(pos "$1")
  awk -v x="$x" -v y="$y" -v bx="$bx" -v by="$by" -v lo="$2" -v hi="$3" -v mx="$4" -v who="$1" 'BEGIN {
    d = sqrt((x - bx) ^ 2 + (y - by) ^ 2)
    ok = d >= lo && d <= hi && (mx == "-" || x <= mx)
    printf "agent %s at %.2f,%.2f: %.2f m from the ball: %s\n", who, x, y, d, ok ? "ok" : "WRONG"
    exit ok ? 0 : 1 }'
}
check 1 0 0.35 -        # the striker has the ball
check 2 1.2 3.0 -       # the supporter keeps behind it
check 3 8 20 -11        # the guard stays before the own goal
