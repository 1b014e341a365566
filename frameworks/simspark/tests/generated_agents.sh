#!/bin/bash
# `kse build --framework simspark` for models/LogicalAgent, models/player_1 and models/player_2,
# one CMake project over the three generated folders, then against the stand-in program:
# 1. LogicalAgent alone must find, turn to and reach the ball (agent_vs_standin.sh);
# 2. the three as a team (tools/team.sh) must split the roles through their P messages: the
#    striker claims the ball and ends at it, the supporter hears the claim and keeps about 2 m
#    behind it, the guard stays before the own goal; on a stand-in where nobody hears anybody the
#    supporter goes for the ball too; and when the striker falls (and says free) the supporter
#    claims the ball at once and goes for it (team_vs_standin.sh --roles). Each game lasts a number
#    of cycles from the kick-off, so a join made slow by the machine's load (here: by a 2.5 s
#    stagger) does not shorten it.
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

echo "== the team, its roles split by P messages over say/hear"
team=("$(agent LogicalAgent)" "$(agent player_1)" "$(agent player_2)")
bash "$here/team_vs_standin.sh" "$standin" "${team[@]}" --roles heard --cycles 2200
echo "== the same team where nobody hears anybody"
bash "$here/team_vs_standin.sh" "$standin" "${team[@]}" --roles deaf --cycles 1400
echo "== the same, the team joining slowly (as on a loaded machine: hundreds of cycles before the kick-off)"
bash "$here/team_vs_standin.sh" "$standin" "${team[@]}" --roles deaf --cycles 1400 --stagger 2.5
echo "== the same team when the striker falls at the ball"
bash "$here/team_vs_standin.sh" "$standin" "${team[@]}" --roles handover --cycles 1800
