#!/bin/bash
# `kse build --framework starcraft MODEL`, build the generated project with CMake (the behavior and its
# stand-in host), then build the same generated files as a loadable bot module (newAIModule/gameInit),
# and hold both to the outcome limits.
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

# 1. The generated project as kse writes it: behavior library + bwapi_standin_host (position-independent,
#    so that step 2 can reuse its library).
cmake -S "$work/out" -B "$work/out/build" "${generator[@]}" "${flags[@]}" -DCMAKE_POSITION_INDEPENDENT_CODE=ON \
  > "$work/configure.log"
cmake --build "$work/out/build" -j 2 > "$work/build.log" || { cat "$work/build.log"; exit 1; }
cmake -DPROGRAM="$work/out/build/bwapi_standin_host" "-DARGS=--frames|$frames|--quiet" "${limits[@]}" \
  -P "$here/check_outcome.cmake"

# 2. The same behavior library as a bot module, loaded by the runner through newAIModule and gameInit
#    (the runtime is compiled in again, position-independent).
mkdir -p "$work/module"
cat > "$work/module/CMakeLists.txt" <<CMAKE
cmake_minimum_required(VERSION 3.18)
project(${model}_module LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 17)
find_package(Threads REQUIRED)
file(GLOB runtime "$source_dir/runtime/src/*.cc")
add_library(${model}_bot MODULE \${runtime})
target_include_directories(${model}_bot PRIVATE "$source_dir/runtime/include")
target_link_libraries(${model}_bot PRIVATE
  -Wl,--whole-archive "$work/out/build/lib${model}_behavior.a" -Wl,--no-whole-archive Threads::Threads dl)
CMAKE
cmake -S "$work/module" -B "$work/module/build" "${generator[@]}" "${flags[@]}" > "$work/module-configure.log"
cmake --build "$work/module/build" -j 2 > "$work/module-build.log" || { cat "$work/module-build.log"; exit 1; }
cmake -DPROGRAM="$runner" "-DARGS=--module|$work/module/build/lib${model}_bot.so|--frames|$frames|--quiet" \
  "${limits[@]}" -P "$here/check_outcome.cmake"
