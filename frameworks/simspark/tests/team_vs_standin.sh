#!/bin/bash
# Runs tools/team.sh with three agent programs against the stand-in program on 127.0.0.1 and
# checks that all three joined, played and ended cleanly.
#
#   team_vs_standin.sh STANDIN AGENT [AGENT2 AGENT3] [--roles heard|deaf|handover] [--cycles N]
#                      [--stagger S] [-- STANDIN_OPTIONS]
#
# The game lasts N server cycles from the kick-off (the stand-in's --play-cycles), which comes 150
# cycles after the third agent's init: how many cycles the team's start takes depends on the
# machine's load (the stand-in steps while tools/team.sh waits for the next agent), so a limit
# counted from the server's start made a game of varying length, and on a loaded machine the
# supporter ran out of time before it reached the ball. --stagger S (tools/team.sh's, default 0.3 s)
# lengthens the join as a loaded machine does, by hundreds of cycles: the outcome must not change.
#
# With one AGENT, it plays all three. --roles checks how the team of LogicalAgent, player_1 and
# player_2 split the roles through their P(sender, receiver, content) messages, from the stand-in's
# log of every say it relayed (CYCLE TEAM UNUM MESSAGE) and the agents' radio figures:
#   heard: the striker (unum 1) claims the ball (inform.mine), the supporter and the guard hear and
#          decode it and never claim the ball themselves; the striker ends at the ball, the
#          supporter 1.2-3 m from it, the guard before the own goal;
#   deaf:  the same team on a stand-in whose hear range is 0 m: nobody hears anybody, so the
#          supporter, 2 m behind the ball, claims it and goes for it too;
#   handover: the stand-in throws the striker over 800 cycles after the kick-off, when it has the
#          ball and the supporter stands 2 m behind; lying, the striker sees nothing and says
#          free; the supporter, which never claimed the ball before, claims it at once and goes
#          for it.
#          (Up again at the ball, the striker does not see the ball at its feet in the stand-in, so
#          the ball is not handed back: that direction is the heard run's.)
# Bounded: the stand-in stops after the game or 40 s, the team after 50 s; every process is
# stopped by its PID.
set -euo pipefail
standin=$1
shift
agents=()
while (($#)) && [[ $1 != --* ]]; do agents+=("$1"); shift; done
((${#agents[@]} == 1)) && agents=("${agents[0]}" "${agents[0]}" "${agents[0]}")
roles=
cycles=1500
stagger=0.3
standin_options=()
while (($#)); do
  case $1 in
    --roles) roles=$2; shift 2 ;;
    --cycles) cycles=$2; shift 2 ;;
    --stagger) stagger=$2; shift 2 ;;
    --) shift; standin_options=("$@"); break ;;
    *) echo "team_vs_standin.sh: unknown option '$1'" >&2; exit 2 ;;
  esac
done
knock=800  # cycles after the kick-off
[[ $roles == deaf ]] && standin_options+=(--hear-range 0)
[[ $roles == handover ]] && standin_options+=(--knock-down "1:+$knock")
here=$(cd "$(dirname "$0")" && pwd)
dir=$(mktemp -d)
server_pid=
cleanup() {
  if [[ -n $server_pid ]] && kill -0 "$server_pid" 2>/dev/null; then kill "$server_pid"; fi
  rm -rf "$dir"
}
trap cleanup EXIT
"$standin" --port-file "$dir/ports" --kickoff-after 150 --kickoff-agents 3 --play-cycles "$cycles" --cycle-ms 4 --wall-timeout 40 \
  --say-log "$dir/says" "${standin_options[@]}" > "$dir/standin.out" 2>&1 &
server_pid=$!
for _ in $(seq 100); do
  [[ -s $dir/ports ]] && break
  sleep 0.05
done
read -r port _ < "$dir/ports"
timeout 50 bash "$here/../tools/team.sh" --port "$port" --stagger "$stagger" -- "${agents[@]}" \
  > "$dir/team.out" 2> "$dir/team.err"
wait "$server_pid"
server_pid=
cat "$dir/team.err" "$dir/team.out" "$dir/standin.out"
[[ $(grep -c "end: server closed the connection" "$dir/team.out") == 3 ]]
for unum in 1 2 3; do grep -q "^agent KSE $unum at " "$dir/standin.out"; done
# The game ran its full length: N cycles from the kick-off's on.
read -r stopped kickoff < <(sed -n 's/^stopped after \([0-9]*\) cycles (play-cycle limit), kick-off at \([0-9]*\),.*/\1 \2/p' "$dir/standin.out")
[[ -n ${kickoff:-} ]]
((stopped == kickoff + cycles - 1))
[[ -z $roles ]] && exit 0

# --- the roles, from the say log and the agents' radio lines ------------------------------------
claims() { grep -cE "^[0-9]+ KSE $1 K[0-9A-Za-z][*0-9A-Za-z]inform\.mine.$" "$dir/says" || true; }
said() {  # first|last, unum, content, after cycle: the cycle of that unum's first/last such message
  awk -v which="$1" -v u="$2" -v w="^K[0-9A-Za-z][*0-9A-Za-z]inform[.]$3.$" -v after="$4" '
    $2 == "KSE" && $3 == u && $4 ~ w && $1 > after { c = $1; if (which == "first") { print c; found = 1; exit } }
    END { if (which == "last" && c != "") print c }' "$dir/says"
}
radio() {  # unum, figure name
  sed -n "s/^radio $1: .* $2 \([0-9]*\).*/\1/p" "$dir/team.out"
}
read -r bx by < <(sed -n 's/.*, ball \([-0-9.e]*\),\([-0-9.e]*\)$/\1 \2/p' "$dir/standin.out")
distance() {  # unum -> metres to the ball at the end
  sed -n "s/^agent KSE $1 at \([-0-9.e]*\),\([-0-9.e]*\),.*/\1 \2/p" "$dir/standin.out" |
    awk -v bx="$bx" -v by="$by" '{ printf "%.2f", sqrt(($1 - bx) ^ 2 + ($2 - by) ^ 2) }'
}
failed=0
expect() {  # description, then a test command
  local what=$1
  shift
  if "$@"; then echo "ok: $what"; else echo "FAILED: $what"; failed=1; fi
}
between() { awk -v v="$1" -v lo="$2" -v hi="$3" 'BEGIN { exit !(v >= lo && v <= hi) }'; }
echo "== roles ($roles): claims said by unum 1/2/3: $(claims 1)/$(claims 2)/$(claims 3);" \
  "decoded by 2/3: $(radio 2 decoded)/$(radio 3 decoded); malformed $(radio 1 malformed)/$(radio 2 malformed)/$(radio 3 malformed);" \
  "to the ball: $(distance 1)/$(distance 2)/$(distance 3) m"
for unum in 1 2 3; do expect "unum $unum heard no malformed team message" test "$(radio "$unum" malformed)" = 0; done
expect "the striker claimed the ball again and again" test "$(claims 1)" -ge 10
if [[ $roles == handover ]]; then
  knocked=$((kickoff + knock))
  released=$(said first 1 free "$knocked")
  taken=$(said first 2 mine "$knocked")
  echo "== handover: striker down at $knocked, says free at ${released:-never}; supporter claims at ${taken:-never}"
  expect "the supporter never claimed the ball while the striker had it" test -z "$(said first 2 mine 0 | awk -v k="$knocked" '$1 <= k')"
  expect "the striker, down and blind, released the ball" test -n "$released"
  expect "the supporter claimed it within 2 s of hearing that" \
    test "${taken:-999999}" -ge "${released:-0}" -a "${taken:-999999}" -le $((${released:-0} + 100))
  expect "the supporter went for the ball" between "$(distance 2)" 0 0.5
elif [[ $roles == heard ]]; then
  expect "the supporter decoded its mates' messages" test "$(radio 2 decoded)" -ge 10
  expect "the guard decoded its mates' messages" test "$(radio 3 decoded)" -ge 10
  expect "the supporter took messages as events" test "$(radio 2 delivered)" -ge 10
  expect "the supporter respected the striker's claim: it never claimed the ball" test "$(claims 2)" = 0
  expect "the guard never claimed the ball" test "$(claims 3)" = 0
  expect "the striker is at the ball" between "$(distance 1)" 0 0.35
  expect "the supporter keeps 1.2-3 m from the ball" between "$(distance 2)" 1.2 3.0
  expect "the guard stays before the own goal" between "$(distance 3)" 8 20
else
  expect "nobody decoded anything" test "$(radio 2 decoded)$(radio 3 decoded)" = 00
  expect "the supporter, hearing no claim, claimed the ball" test "$(claims 2)" -ge 1
  expect "the supporter went for the ball too" between "$(distance 2)" 0 1.0
fi
exit $failed
