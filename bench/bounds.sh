#!/usr/bin/env bash
# bounds.sh KSE DIR: `kse check` time and memory on inputs of 1 000, 10 000 and 100 000 items (issue 18),
# written into DIR, and the growth per 10x. Prints bench/run's rows,
#   ROW|what|kse|detail|ratio|target|status|note
# and exits 1 when a target is missed or the growth is clearly super-linear. Workloads:
#   unused  `u = a.b` and N formulas `Xi = pi.qi` the root does not use (N warnings, one per line)
#   errors  `u = a.b` and N formulas `Xi = pi..qi` (N syntax errors, one per line)
#   copies  `s = |C~|K`, `C = a | ... | j`, K = N/10 copies of a 10-activity choice (N activity
#           states; 9 "two unguarded transitions" warnings per copy, each naming two transition keys)
# Each run is capped at KSE_BOUNDS_CPU_LIMIT CPU seconds (default 300; `ulimit -t`, so the cap does
# not depend on the machine's load): a stopped run counts as missed and shows the CPU time it had.
set -euo pipefail
kse=${1:?usage: bounds.sh KSE DIR}
dir=${2:?usage: bounds.sh KSE DIR}
cap=${KSE_BOUNDS_CPU_LIMIT:-300}
sizes=(1000 10000 100000)
mkdir -p "$dir"
failed=0

generate() {  # CASE N FILE
  case $1 in
    unused) awk -v n="$2" 'BEGIN { print "u = a.b"; for (i = 1; i <= n; i++) printf "X%d = p%d.q%d\n", i, i, i }' >"$3" ;;
    errors) awk -v n="$2" 'BEGIN { print "u = a.b"; for (i = 1; i <= n; i++) printf "X%d = p%d..q%d\n", i, i, i }' >"$3" ;;
    copies) printf 's = |C~|%d\nC = a | b | c | d | e | f | g | h | i | j\n' "$(($2 / 10))" >"$3" ;;
  esac
}

for what in unused errors copies; do
  declare -A cpu=() kib=()
  for n in "${sizes[@]}"; do
    live=$dir/${what}_$n/m.live
    mkdir -p "$(dirname "$live")"
    generate "$what" "$n" "$live"
    # Exit 1 is the expected "the model has errors"; SIGXCPU (exit 152) or SIGKILL at the hard limit
    # (137) is the cap.
    rc=0
    /usr/bin/time -f '%e %U %S %M' -o "$dir/${what}_$n.time" bash -c 'ulimit -t "$0" && exec "$1" check "$2"' \
      "$cap" "$kse" "$live" >/dev/null 2>"$dir/${what}_$n.err" || rc=$?
    read -r wall user sys peak < <(tail -1 "$dir/${what}_$n.time")
    secs=$(awk -v u="$user" -v s="$sys" 'BEGIN { printf "%.2f", u + s }')
    mib=$(awk -v k="$peak" 'BEGIN { printf "%.0f", k / 1024 }')
    cpu[$n]=$secs
    kib[$n]=$peak
    summary=$(tail -1 "$dir/${what}_$n.err")
    ok=-
    target=-
    if [[ $rc == 152 || $rc == 137 ]]; then
      ok=MISSED
      summary="stopped at the limit of $cap CPU s"
    elif [[ $rc != 0 && $rc != 1 ]]; then
      ok=MISSED
      summary="exit $rc: $summary"
    fi
    if [[ $n == 100000 ]]; then
      target="<= 5 CPU s, <= 1024 MiB"
      [[ $ok == MISSED ]] || { awk -v s="$secs" -v m="$mib" 'BEGIN { exit !(s <= 5 && m <= 1024) }' && ok=met || ok=MISSED; }
    fi
    [[ $ok == MISSED ]] && failed=1
    echo "ROW|check $what $n|$secs CPU s ($wall s wall)|peak $mib MiB|-|$target|$ok|$summary"
  done
  # Growth per 10x: linear is 10x. Times below 0.1 s are mostly start-up and the 10 ms clock, so
  # only a base of at least 0.1 s is judged; memory always is (start-up is about 8 MiB).
  for step in "1000 10000" "10000 100000"; do
    read -r a b <<<"$step"
    t=$(awk -v x="${cpu[$a]}" -v y="${cpu[$b]}" 'BEGIN { if (x < 0.01) x = 0.01; printf "%.1f", y / x }')
    m=$(awk -v x="${kib[$a]}" -v y="${kib[$b]}" 'BEGIN { printf "%.1f", y / x }')
    ok=met
    awk -v r="$t" -v x="${cpu[$a]}" -v mr="$m" 'BEGIN { exit !((x < 0.1 || r <= 20) && mr <= 20) }' || { ok=MISSED; failed=1; }
    echo "ROW|check $what growth|$a -> $b|memory ${m}x|CPU ${t}x|<= 20x per 10x (linear: 10x)|$ok|CPU judged only from a base >= 0.1 s"
  done
  unset cpu kib
done
exit $failed
