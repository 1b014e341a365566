#!/bin/bash
# Starts a team of agent programs together and stops them together, by their process ids.
#
#   team.sh [--host H] [--port P] [--team NAME] [--stagger S] [--ready-timeout S] [--no-hold]
#           [--cycles N] [--] AGENT [AGENT ...]
#
# Agent k (1-based) runs as `AGENT --host H --port P --team NAME --unum k --beam X,Y,DEG
# --say-slots N --connected-file F --ready-file R` with the beam spot of a simple formation; its
# message role is k (the host's default: the unum), and N, the number of agents, is the number of
# turns of the team's say schedule.
# Each agent is placed on the field before the next one starts: the script waits for its
# --ready-file (the server has taken its init), then --stagger seconds (default 0.5). The real
# server creates every body at one spawn spot until its init moves it, so two agents connected
# too close together overlap there and are thrown apart (a fixed delay is not enough on a loaded
# machine).
# While agent k > 1 connects, the agents already started are held (SIGSTOP) until k has sent its
# scene (its --connected-file appears), then resumed (SIGCONT). A sync-mode rcssserver3d does not
# step while it waits for their (syn), and it must read a new agent's scene within 5 cycles of
# accepting it: a later scene leaves it waiting forever for the new agent's (syn), and every
# agent goes silent. --no-hold turns the hold off (agents that are not this host program).
# An agent not connected or not placed within --ready-timeout seconds (default 60) stops the
# team, with a message that says which step it missed. --cycles N stops agent 1 after N server
# cycles and then the others (SIGTERM; the host program ends its run and prints its figures), so
# the team ends at one server time; without it, the agents end when the server closes. (A limit
# per agent ended each one N cycles after its own start: the striker, started first, left first,
# and the supporter took the ball once its claim had lapsed.) The script ends when every agent has
# ended; on SIGINT or SIGTERM it sends SIGTERM (and SIGCONT) to each agent it started, by PID,
# then waits. Exit status: 0 when every agent exited 0, else 1.
set -uo pipefail
host=127.0.0.1
port=3100
team=KSE
stagger=0.5
ready_timeout=60
hold=1
cycles=()
while (($#)); do
  case $1 in
    --host) host=$2; shift 2 ;;
    --port) port=$2; shift 2 ;;
    --team) team=$2; shift 2 ;;
    --stagger) stagger=$2; shift 2 ;;
    --ready-timeout) ready_timeout=$2; shift 2 ;;
    --no-hold) hold=0; shift ;;
    --cycles) cycles=(--cycles "$2"); shift 2 ;;
    --) shift; break ;;
    -*) echo "team.sh: unknown option '$1'" >&2; exit 2 ;;
    *) break ;;
  esac
done
if (($# == 0)); then
  echo "usage: team.sh [--host H] [--port P] [--team NAME] [--stagger S] [--ready-timeout S] [--no-hold] [--cycles N] [--] AGENT..." >&2
  exit 2
fi
# Formation (own goal at -x): striker near the centre, supporter behind it, guard before the goal.
beams=("-1.5,0,0" "-5,2,0" "-12,0,0" "-5,-2,0" "-8,4,0" "-8,-4,0")
pids=()
ready_dir=$(mktemp -d "${TMPDIR:-/tmp}/kse-team.XXXXXX") || exit 1
stop_all() {
  for pid in "${pids[@]}"; do kill -TERM "$pid" 2>/dev/null; kill -CONT "$pid" 2>/dev/null; done
}
trap 'stop_all' INT TERM
trap 'rm -rf "$ready_dir"' EXIT
# Sends signal $1 to every agent started so far.
signal_all() {
  local pid
  for pid in "${pids[@]}"; do kill "-$1" "$pid" 2>/dev/null; done
}
# Waits (up to 1 s) until every agent started so far is stopped: a signal takes effect only when
# its target next runs, which a loaded machine may delay. Without /proc it does not wait.
wait_stopped() {
  local pid state
  for pid in "${pids[@]}"; do
    for _ in $(seq 50); do
      [[ -r /proc/$pid/stat ]] || break
      state=$(sed 's/.*) //' "/proc/$pid/stat" 2>/dev/null) || break
      state=${state%% *}
      [[ $state == [TtZ] ]] && break
      sleep 0.02
    done
  done
}
# Waits until file $1 exists while agent pid $2 runs; 0 = there, 1 = the agent ended, 2 = timeout.
wait_file() {
  local deadline=$((SECONDS + ready_timeout))
  until [[ -e $1 ]]; do
    kill -0 "$2" 2>/dev/null || { [[ -e $1 ]] && return 0; return 1; }
    ((SECONDS < deadline)) || return 2
    sleep 0.02
  done
}
# Reports why agent $1 (pid $2) missed step $3 (wait_file's status $4), then stops the team.
fail() {
  local who="$team $1" status
  if (($4 == 1)); then
    wait "$2"; status=$?
    if [[ $3 == connect ]]; then
      echo "team.sh: $who exited (status $status) before it connected to $host:$port" >&2
    else
      echo "team.sh: $who exited (status $status) after connecting, before the server placed it" >&2
    fi
  elif [[ $3 == connect ]]; then
    echo "team.sh: $who did not connect to $host:$port and send its scene within" \
      "${ready_timeout} s" >&2
  else
    echo "team.sh: $who connected and sent its scene, but the server did not place it on the" \
      "field within ${ready_timeout} s (no message with its unum came back)" >&2
  fi
  echo "team.sh: stopping the team" >&2
  stop_all
  for pid in "${pids[@]}"; do wait "$pid"; done
  exit 1
}
unum=0
for agent in "$@"; do
  unum=$((unum + 1))
  beam=${beams[$(((unum - 1) % ${#beams[@]}))]}
  held=0
  if ((hold && unum > 1)); then
    # Hold the agents on the field, so the server cannot step before it has read the scene.
    signal_all STOP
    wait_stopped
    held=1
  fi
  limit=()
  ((unum == 1)) && limit=("${cycles[@]}")
  "$agent" --host "$host" --port "$port" --team "$team" --unum "$unum" --beam "$beam" \
    --say-slots "$#" --connected-file "$ready_dir/$unum.connected" --ready-file "$ready_dir/$unum" "${limit[@]}" &
  pids+=($!)
  echo "team.sh: started $agent as $team $unum (pid ${pids[-1]}, beam $beam)" >&2
  wait_file "$ready_dir/$unum.connected" "${pids[-1]}"; rc=$?
  ((held)) && signal_all CONT
  ((rc == 0)) || fail "$unum" "${pids[-1]}" connect "$rc"
  wait_file "$ready_dir/$unum" "${pids[-1]}"; rc=$?
  ((rc == 0)) || fail "$unum" "${pids[-1]}" place "$rc"
  ((unum < $#)) && sleep "$stagger"
done
status=0
if ((${#cycles[@]})); then
  wait "${pids[0]}" || status=1
  for pid in "${pids[@]:1}"; do kill -TERM "$pid" 2>/dev/null; done
fi
for pid in "${pids[@]}"; do
  wait "$pid" || status=1
done
exit $status
