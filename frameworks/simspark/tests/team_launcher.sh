#!/bin/bash
# Checks tools/team.sh's start protocol with stub agents (no server): agent k starts only after
# agent k-1 is placed, the agents already started are held (stopped) while agent k connects and run
# again afterwards, --no-hold leaves them running, and each missed step stops the team with a
# message that names it.
#
#   team_launcher.sh
#
# A stub agent records the state of the agents started before it (from /proc, 'T' = stopped),
# creates its --connected-file and --ready-file unless told to fail (STUB_FAIL=connect|place), and
# runs until it is stopped by team.sh or its 20 s are up. Bounded: every team.sh run is under
# `timeout 30`.
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
team_sh=$here/../tools/team.sh
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
cat > "$dir/stub" <<'STUB'
#!/bin/bash
unum= connected= ready=
while (($#)); do
  case $1 in
    --unum) unum=$2; shift 2 ;;
    --connected-file) connected=$2; shift 2 ;;
    --ready-file) ready=$2; shift 2 ;;
    --*) shift 2 ;;
    *) shift ;;
  esac
done
states=
for f in "$STUB_DIR"/pid.*; do
  [[ -e $f ]] || continue
  read -r pid < "$f"
  states+="${f##*.}:$(cut -d' ' -f3 "/proc/$pid/stat" 2>/dev/null || echo gone) "
done
echo "$unum saw ${states% }" >> "$STUB_DIR/log"
echo $$ > "$STUB_DIR/pid.$unum"
[[ ${STUB_FAIL:-}:${STUB_FAIL_UNUM:-2} == connect:$unum ]] && exit 3
touch "$connected"
[[ ${STUB_FAIL:-}:${STUB_FAIL_UNUM:-2} == place:$unum ]] && { sleep 20; exit 0; }
[[ ${STUB_FAIL:-}:${STUB_FAIL_UNUM:-2} == quit:$unum ]] && exit 4
touch "$ready"
for _ in $(seq 200); do sleep 0.1; done
STUB
chmod +x "$dir/stub"
failures=0
check() {  # check NAME CONDITION-RESULT
  if [[ $2 == 0 ]]; then echo "ok: $1"; else echo "FAILED: $1" >&2; failures=$((failures + 1)); fi
}
# Runs team.sh with three stubs; $1 = run name, the rest = team.sh options. The stubs of a run that
# does not fail on its own are stopped after they all started.
run() {
  local name=$1; shift
  mkdir -p "$dir/$name"
  STUB_DIR=$dir/$name timeout 30 bash "$team_sh" --port 9 --stagger 0 --ready-timeout 3 "$@" -- \
    "$dir/stub" "$dir/stub" "$dir/stub" > "$dir/$name/out" 2> "$dir/$name/err" &
  local pid=$!
  for _ in $(seq 100); do
    [[ -e $dir/$name/pid.3 ]] && break
    kill -0 "$pid" 2>/dev/null || break
    sleep 0.1
  done
  if [[ -e $dir/$name/pid.3 ]]; then sleep 0.3; kill -TERM "$pid"; fi
  wait "$pid" || true
}
export STUB_DIR
run hold
grep -qx "2 saw 1:T" "$dir/hold/log"; check "agent 2 starts while agent 1 is held" $?
grep -qx "3 saw 1:T 2:T" "$dir/hold/log"; check "agent 3 starts while agents 1 and 2 are held" $?
run nohold --no-hold
grep -qx "3 saw 1:[SR] 2:[SR]" "$dir/nohold/log"; check "--no-hold leaves agents 1 and 2 running" $?
STUB_FAIL=connect run connect
grep -q "KSE 2 exited (status 3) before it connected to 127.0.0.1:9" "$dir/connect/err"
check "an agent that exits before connecting is named" $?
[[ ! -e $dir/connect/pid.3 ]]; check "the team stops before agent 3 starts" $?
STUB_FAIL=place run place
placed_msg="KSE 2 connected and sent its scene, but the server did not place it on the field within 3 s"
grep -q "$placed_msg" \
  "$dir/place/err"
check "an agent connected but not placed is named" $?
STUB_FAIL=quit run quit
grep -q "KSE 2 exited (status 4) after connecting, before the server placed it" "$dir/quit/err"
check "an agent that exits after connecting is named" $?
# After a failure, no stub of that run may still run (held ones included).
left=0
for f in "$dir"/*/pid.*; do
  read -r pid < "$f"
  if kill -0 "$pid" 2>/dev/null && [[ $(cut -d' ' -f3 "/proc/$pid/stat") != Z ]]; then left=1; fi
done
check "every stub has ended" $left
if ((failures)); then
  for f in "$dir"/*/err "$dir"/*/log; do echo "== $f"; cat "$f"; done >&2
  exit 1
fi
