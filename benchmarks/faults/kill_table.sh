#!/usr/bin/env bash
# kill_table.sh: kill -9 of each node at a random time of real flights
# started by scripts/fly.sh, N trials per node, and what the recording kept.
# For each trial: fly.sh's exit code (137 expected: the killed node's signal)
# and whether its FAILED file names the killed node; the steps the survivors
# say were flown (their "lost peer; flushing ..." log line: states computed
# or received, controls applied or sent) against the steps in the recording
# (fahv_bag info): lost = flown steps missing from the recording.
#
#   benchmarks/faults/kill_table.sh [--trials N] [--domain D] [--nodes LIST] [--horizon S]
#
# Prints one line per trial and a table: node, trials, exit code named the
# fault, FAILED named the node, trials with lost steps, steps lost (total).
set -uo pipefail
repo="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
build="${FAHV_BUILD_DIR:-$repo/build}"
trials=20 domain=199 nodes="controller_node plant_node reference_node" horizon=60
while (($#)); do
  case "$1" in
    --trials) trials="$2"; shift ;;
    --domain) domain="$2"; shift ;;
    --nodes) nodes="${2//,/ }"; shift ;;
    --horizon) horizon="$2"; shift ;;
    *) echo "usage: $0 [--trials N] [--domain D] [--nodes LIST] [--horizon S]" >&2; exit 2 ;;
  esac
  shift
done
work="$(mktemp -d /tmp/fahv_kill_table.XXXXXX)"
node_pid() {  # node_pid RUN_DIR NAME: pid of the flight's node NAME (a /proc scan)
  local p cmd
  for p in /proc/[0-9]*; do
    cmd="$( { tr '\0' ' ' < "$p/cmdline"; } 2>/dev/null)" || continue
    [[ "$cmd" == *"$1/"* && "$cmd" == *"/bin/$2 "* ]] && { echo "${p#/proc/}"; return; }
  done
}
last_step() {  # last_step TEXT WHAT: N of "WHAT steps 0..N" in TEXT, -1 for "no steps"
  local m
  m=$(grep -oE "$2 (steps 0\.\.[0-9]+|no steps)" <<< "$1" | tail -1)
  [[ "$m" == *"no steps" || -z "$m" ]] && { echo -1; return; }
  echo "${m##*..}"
}
count_of() {  # count_of INFO TOPIC
  local c
  c=$(grep -E "Topic: $2 \|" <<< "$1" | grep -oE "Count: [0-9]+" | grep -oE "[0-9]+")
  echo "${c:-0}"
}

declare -A named_code named_failed lossy lost_total
for node in $nodes; do named_code[$node]=0 named_failed[$node]=0 lossy[$node]=0 lost_total[$node]=0; done
printf '%-16s %5s %8s %5s %7s %7s %7s %7s %7s %5s\n' node trial "kill@ms" rc states s_rec controls c_rec refs lost
for node in $nodes; do
  for ((k = 1; k <= trials; k++)); do
    run="$work/$node.$k"
    FAHV_BUILD_DIR="$build" "$repo/scripts/fly.sh" case1 --horizon "$horizon" --domain "$domain" \
      --no-plots --flight-id "kt$k" --out "$run" > "$run.log" 2>&1 &
    fly=$!
    # Until the plant flies (its first progress line), then a random time in 0.2-3 s.
    for ((w = 0; w < 600; w++)); do
      grep -q "t =" "$run/logs/plant_node.log" 2>/dev/null && break
      sleep 0.05
    done
    delay=$((200 + RANDOM % 2800))
    sleep "$(printf '%d.%03d' $((delay / 1000)) $((delay % 1000)))"
    victim=$(node_pid "$run" "$node")
    [[ -n "$victim" ]] && kill -KILL "$victim"
    wait "$fly"; rc=$?
    ((rc == 137)) && named_code[$node]=$((named_code[$node] + 1))
    grep -q "failed: $node (pid $victim) crashed or was killed (signal 9)" "$run/FAILED" 2>/dev/null &&
      named_failed[$node]=$((named_failed[$node] + 1))
    logs="$(cat "$run/logs/"*_node.log 2>/dev/null)"
    s=$(last_step "$logs" "states computed"); s2=$(last_step "$logs" "plant states received")
    c=$(last_step "$logs" "controls applied"); c2=$(last_step "$logs" "controls sent")
    ((s2 > s)) && s=$s2
    ((c2 > c)) && c=$c2
    info="$("$build/bin/fahv_bag" info "$run/recording.mcap" 2>&1)"
    sr=$(count_of "$info" /fahv/plant/state); cr=$(count_of "$info" /fahv/control)
    rr=$(count_of "$info" /fahv/reference)
    lost=0
    ((s + 1 > sr)) && lost=$((lost + s + 1 - sr))
    ((c + 1 > cr)) && lost=$((lost + c + 1 - cr))
    ((cr > rr)) && lost=$((lost + cr - rr))  # a control without its reference
    ((lost > 0)) && lossy[$node]=$((lossy[$node] + 1))
    lost_total[$node]=$((lost_total[$node] + lost))
    printf '%-16s %5d %8d %5d %7d %7d %7d %7d %7d %5d\n' "$node" "$k" "$delay" "$rc" $((s + 1)) "$sr" \
      $((c + 1)) "$cr" "$rr" "$lost"
  done
done
echo
printf '%-16s %6s %16s %18s %16s %12s\n' node trials "exit code 137" "FAILED names it" "trials w/ loss" "steps lost"
for node in $nodes; do
  printf '%-16s %6d %16d %18d %16d %12d\n' "$node" "$trials" "${named_code[$node]}" \
    "${named_failed[$node]}" "${lossy[$node]}" "${lost_total[$node]}"
done
rm -rf "$work"
