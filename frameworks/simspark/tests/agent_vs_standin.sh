#!/bin/bash
# Runs the agent program against the stand-in server program on 127.0.0.1 (ephemeral ports) and
# checks that the agent reached the ball. Usage: agent_vs_standin.sh STANDIN AGENT [AGENT_ARGS...]
set -euo pipefail
standin=$1
agent=$2
shift 2
dir=$(mktemp -d)
server_pid=
cleanup() {
  if [[ -n $server_pid ]] && kill -0 "$server_pid" 2>/dev/null; then kill "$server_pid"; fi
  rm -rf "$dir"
}
trap cleanup EXIT
"$standin" --port-file "$dir/ports" --kickoff-after 20 --cycles 2500 --wall-timeout 30 \
  > "$dir/standin.out" 2>&1 &
server_pid=$!
for _ in $(seq 100); do
  [[ -s $dir/ports ]] && break
  sleep 0.05
done
read -r port _ < "$dir/ports"
timeout 40 "$agent" --port "$port" "$@" > "$dir/agent.out"
wait "$server_pid"
server_pid=
cat "$dir/agent.out" "$dir/standin.out"
# "cycles N first_ball_seen N reached_ball N falls N ..."
read -r _ cycles _ seen _ reached _ falls _ < "$dir/agent.out"
if (( cycles != 2500 || seen < 0 || reached < 0 || falls != 0 )); then
  echo "FAIL: expected 2500 cycles, the ball seen and reached, no fall" >&2
  exit 1
fi
grep -q "stopped after 2500 cycles (cycle limit)" "$dir/standin.out"
