#!/bin/bash
# Runs tools/team.sh with three agent programs against the stand-in program on 127.0.0.1 and
# checks that all three joined, played and ended cleanly. Usage: team_vs_standin.sh STANDIN AGENT
set -euo pipefail
standin=$1
agent=$2
here=$(cd "$(dirname "$0")" && pwd)
dir=$(mktemp -d)
server_pid=
cleanup() {
  if [[ -n $server_pid ]] && kill -0 "$server_pid" 2>/dev/null; then kill "$server_pid"; fi
  rm -rf "$dir"
}
trap cleanup EXIT
"$standin" --port-file "$dir/ports" --kickoff-after 150 --cycles 2000 --cycle-ms 4 --wall-timeout 40 \
  > "$dir/standin.out" 2>&1 &
server_pid=$!
for _ in $(seq 100); do
  [[ -s $dir/ports ]] && break
  sleep 0.05
done
read -r port _ < "$dir/ports"
timeout 50 bash "$here/../tools/team.sh" --port "$port" --stagger 0.3 -- "$agent" "$agent" "$agent" \
  > "$dir/team.out" 2> "$dir/team.err"
wait "$server_pid"
server_pid=
cat "$dir/team.err" "$dir/team.out" "$dir/standin.out"
[[ $(grep -c "end: server closed the connection" "$dir/team.out") == 3 ]]
for unum in 1 2 3; do grep -q "^agent KSE $unum at " "$dir/standin.out"; done
grep -q "stopped after 2000 cycles (cycle limit)" "$dir/standin.out"
