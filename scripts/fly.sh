#!/usr/bin/env bash
# fly.sh: one distributed fahvsim run. Every node is its own process on one DDS
# domain; the run folder collects the configuration used, the gains, the
# recording, CSVs, plots and the summary.
#
#   scripts/fly.sh case1|case2 [--controller asmc|asmc_integral|baseline] [--config FILE]
#                  [--domain N] [--out DIR] [--horizon S] [--no-record] [--no-plots] [--trace]
#                  [--flight-id ID] [--namespaced] [--peers HOST[,HOST...]]
#                  [--discovery-server ADDR[:PORT]] [--multicast] [--only NODE[,NODE...]]
#                  [--wait-for NAME...] [--security DIR] [--set KEY.PATH=VALUE ...]
#
# --set KEY.PATH=VALUE (repeatable) sets one configuration key for this flight:
# a sim.yaml key (loop.horizon_s=60, controller.asmc.delta=0.02), vehicle.<key>
# or design.<key> (the gains are then synthesized for the overridden files).
# Each is checked as the file's own value (docs/configuration.md) before
# anything is created, and listed in the run folder's config/overrides.txt.
# A flight is local to this host by default (loopback only, no multicast);
# --peers / --discovery-server / --multicast reach other hosts (README
# "Flights across hosts"). Every flight has an id (--flight-id, else one made
# here): nodes match only peers of the same flight. --only starts a subset of
# the nodes (the others run on another host with the same --flight-id).
# --wait-for NAME...: the nodes hold step 0 until each named DDS participant
# (an observer) has matched their monitor topics (/fahv/monitor/plant/state,
# /fahv/monitor/reference, /fahv/monitor/control), so it misses nothing.
# --security DIR: DDS-Security with the files scripts/make_security.sh made
# in DIR (every node authenticated, discovery and data encrypted, each node
# allowed its own topics only, in the partitions of the flight DIR was made
# for: DIR/flight_id is the flight's id, and another --flight-id is refused);
# a node refuses to start (exit code 2) naming a missing or invalid file.
#
# Synthesis runs first when the gains are missing or stale (their recorded input
# hashes differ from the vehicle and design files). A process that fails makes
# the launcher stop the others and exit with that process's code, naming it;
# Ctrl-C stops all. Exit codes: the project's table (fahv_config exit-codes,
# README "Exit codes"); configuration is read by fahv_config, never by hand.
set -uo pipefail

repo="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${FAHV_BUILD_DIR:-$repo/build}"
FAHV_EXIT_USAGE=2  # until the table is read below (fahv_config may not be built yet)
say() { printf 'fly: %s\n' "$*"; }
die() { printf 'fly: error: %s\n' "$*" >&2; exit "$FAHV_EXIT_USAGE"; }
usage() { sed -n '6,17p' "${BASH_SOURCE[0]}" | sed 's/^# \{0,1\}//'; }

case_name="" controller="" config="$repo/config/sim.yaml" domain="${ROS_DOMAIN_ID:-0}"
out="" horizon="" record=1 plots=1 trace=0
wait_for=()
set_args=() synth_set=()
flight_id="" namespaced=0 peers=() discovery_server="" multicast=0 only="" security=""
while (($#)); do
  case "$1" in
    case1|case2) case_name="$1" ;;
    --controller) controller="${2:?--controller needs a name}"; shift ;;
    --config) config="${2:?--config needs a file}"; shift ;;
    --domain) domain="${2:?--domain needs a number}"; shift ;;
    --out) out="${2:?--out needs a folder}"; shift ;;
    --horizon) horizon="${2:?--horizon needs seconds}"; shift ;;
    --no-record) record=0 ;;
    --no-plots) plots=0 ;;
    --trace) trace=1 ;;  # full-precision per-step CSV from the plant (~260 MB for 300 s)
    --flight-id) flight_id="${2:?--flight-id needs an id}"; shift ;;
    --namespaced) namespaced=1 ;;
    --peers) IFS=',' read -r -a more <<< "${2:?--peers needs HOST[,HOST...]}"; peers+=("${more[@]}"); shift ;;
    --discovery-server) discovery_server="${2:?--discovery-server needs ADDR[:PORT]}"; shift ;;
    --multicast) multicast=1 ;;
    --only) only="${2:?--only needs NODE[,NODE...]}"; shift ;;
    --security) security="${2:?--security needs a folder}"; shift ;;
    --set)
      [[ -n "${2:-}" ]] || die "--set needs KEY.PATH=VALUE"
      set_args+=(--set "$2")
      [[ "$2" == vehicle.* || "$2" == design.* ]] && synth_set+=(--set "$2")
      shift ;;
    --wait-for)
      [[ -n "${2:-}" && "${2:0:1}" != "-" ]] || die "--wait-for needs at least one participant name"
      while [[ -n "${2:-}" && "${2:0:1}" != "-" && "$2" != case1 && "$2" != case2 ]]; do
        wait_for+=("$2"); shift
      done ;;
    -h|--help) usage; exit 0 ;;
    *) usage >&2; die "unknown argument '$1'" ;;
  esac
  shift
done
[[ -n "$case_name" ]] || { usage >&2; die "name the case: case1 or case2"; }
[[ -e "$config" ]] || die "configuration file '$config' does not exist"
[[ -f "$config" ]] || die "configuration file '$config' is not a regular file (a directory, device or FIFO)"
[[ "$domain" =~ ^(0|[1-9][0-9]{0,2})$ ]] && ((10#$domain <= 232)) ||
  die "--domain '$domain': expected a decimal integer 0..232 (no leading zero)"
if [[ -n "$security" ]]; then
  [[ -d "$security" ]] ||
    die "--security '$security': no such folder (make it with scripts/make_security.sh '$security')"
  security="$(cd "$security" && pwd)"
  # The permissions name the flight's partitions (make_security.sh --flight-id).
  [[ -f "$security/flight_id" ]] ||
    die "--security '$security': no flight_id file (made by an older make_security.sh: make the folder again)"
  sec_flight="$(<"$security/flight_id")"
  if [[ -n "$flight_id" && "$flight_id" != "$sec_flight" ]]; then
    die "--flight-id '$flight_id': the security folder '$security' is for flight '$sec_flight' (its permissions allow that flight's partitions only; make_security.sh DIR --flight-id $flight_id)"
  fi
  flight_id="$sec_flight"
fi
# A flight id: a ROS 2 name token (letters, digits, '_'; a letter first), unique per flight.
if [[ -z "$flight_id" ]]; then
  flight_id="f$(date -u +%Y%m%d%H%M%S)_$$_$RANDOM"
fi
[[ "$flight_id" =~ ^[A-Za-z][A-Za-z0-9_]{0,39}$ ]] ||
  die "--flight-id '$flight_id': expected 1-40 letters, digits or '_', starting with a letter"
wanted() {  # wanted NODE: is NODE started here (--only)?
  [[ -z "$only" ]] || [[ ",$only," == *",$1,"* ]]
}
if [[ -n "$only" ]]; then
  for n in ${only//,/ }; do
    [[ "$n" =~ ^(plant_node|reference_node|controller_node|recorder_node)$ ]] ||
      die "--only '$n': expected plant_node, reference_node, controller_node or recorder_node"
  done
fi
for exe in plant_node reference_node controller_node synthesis_tool fahv_config; do
  [[ -x "$build/bin/$exe" ]] || die "$build/bin/$exe is missing: run scripts/setup.sh first"
done
fahv_config="$build/bin/fahv_config"
eval "$("$fahv_config" exit-codes)" || die "cannot read the exit-code table from $fahv_config"
recorder="$build/bin/recorder_node"
if ((record)) && [[ ! -x "$recorder" ]]; then
  say "recorder_node is not built: running without a recording"
  record=0
fi
# The whole run configuration, with the options the nodes will get, is checked
# before anything is created: a bad value leaves no run folder.
overrides=(--case "$case_name" "${set_args[@]}")
[[ -n "$controller" ]] && overrides+=(--controller "$controller")
[[ -n "$horizon" ]] && overrides+=(--horizon "$horizon")
"$fahv_config" check "$config" "${overrides[@]}" || exit "$FAHV_EXIT_USAGE"
if [[ -z "$controller" ]]; then
  controller="$("$fahv_config" get "$config" controller.name "${set_args[@]}")" ||
    exit "$FAHV_EXIT_USAGE"
fi

# --- the run folder ----------------------------------------------------------
if [[ -z "$out" ]]; then
  out="$repo/runs/${case_name}_${controller}_$(date -u +%Y%m%dT%H%M%SZ)"
fi
if [[ -e "$out" && -n "$(ls -A "$out" 2>/dev/null)" ]]; then
  die "run folder '$out' exists and is not empty: choose another --out (nothing was overwritten)"
fi
mkdir -p "$out/config" "$out/logs" || die "cannot create '$out'"
out="$(cd "$out" && pwd)"
# From here on a flight that fails is marked: FAILED in the run folder says why.
# A full disk (--trace fills it) must not leave FAILED and the node logs empty:
# each is given 16 KiB reserved beyond its end (fallocate --keep-size) before
# anything can fill the disk, the logs are appended to, and FAILED is rewritten
# in place (no truncation that would give its block away), then cut to length.
reserve() { : >> "$1" && { fallocate -n -l 16384 "$1" 2>/dev/null || true; }; }
mark_failed() {  # mark_failed LINE...: FAILED holds these lines
  local text; text="$(printf '%s\n' "$@")"$'\n'
  printf '%s' "$text" 1<> "$out/FAILED" && truncate -s "$(printf '%s' "$text" | wc -c)" "$out/FAILED"
}
reserve "$out/FAILED"
# Until the flight has ended well, FAILED says the launcher did not see it
# end: what a killed launcher leaves (its nodes stop with it, PR_SET_PDEATHSIG).
mark_failed "failed: the launcher (fly.sh, pid $$) ended before the flight did (killed?)"

# The configuration used, self-contained: sim.yaml points at the copies.
"$fahv_config" snapshot "$config" "$out/config" || {
  mark_failed "never flown: the configuration could not be copied"; exit "$FAHV_EXIT_USAGE"; }
run_config="$out/config/sim.yaml"
vehicle="$out/config/vehicle.yaml"
design="$out/config/design.yaml"
if ((${#set_args[@]})); then
  printf '%s %s\n' "${set_args[@]}" > "$out/config/overrides.txt"
fi
# The flight's last step and the reference's look-ahead, for the recorder's
# check of its sources (it refuses steps beyond the flight or far ahead).
steps_args=("${set_args[@]}")
[[ -n "$horizon" ]] && steps_args+=(--horizon "$horizon")
read -r last_step lookahead < <("$fahv_config" steps "$run_config" "${steps_args[@]}") &&
  [[ "$last_step" =~ ^[0-9]+$ && "$lookahead" =~ ^[0-9]+$ ]] || {
  mark_failed "never flown: fahv_config steps failed"; die "cannot read the flight's steps from $run_config"; }

# --- gains: synthesize when missing or stale ----------------------------------
synth="$build/bin/synthesis_tool"
# One cached gains file per set of vehicle/design overrides.
cache="$build/gains/gains.yaml"
if ((${#synth_set[@]})); then
  cache="$build/gains/gains_$(printf '%s\n' "${synth_set[@]}" | sha256sum | cut -c1-16).yaml"
fi
mkdir -p "$build/gains"
if "$synth" --check-fresh "$cache" --vehicle "$vehicle" --design "$design" "${synth_set[@]}" >/dev/null 2>&1; then
  say "gains up to date ($cache)"
else
  say "synthesizing gains (missing or stale)"
  "$synth" --vehicle "$vehicle" --design "$design" "${synth_set[@]}" --out "$cache" > "$out/logs/synthesis_tool.log" 2>&1
  code=$?
  if ((code != 0)); then
    tail -20 "$out/logs/synthesis_tool.log" >&2
    printf 'fly: error: synthesis_tool failed with code %d (log: %s)\n' "$code" "$out/logs/synthesis_tool.log" >&2
    mark_failed "never flown: synthesis_tool failed with code $code (logs/synthesis_tool.log)"
    exit "$code"
  fi
  grep -E "r\*|eig\(Am\)|residual" "$out/logs/synthesis_tool.log" | head -8 | sed 's/^/  /'
fi
cp "$cache" "$out/gains.yaml" || { mark_failed "never flown: cannot copy $cache"; die "cannot copy $cache"; }
# The nodes' own start-up rules (gains content digest, made for this vehicle;
# the controller's settings against the gains and the period),
# before any node starts.
if ! "$fahv_config" check "$run_config" --gains "$out/gains.yaml" "${overrides[@]}"; then
  mark_failed "never flown: the gains file or the controller settings do not pass the nodes' check"
  exit "$FAHV_EXIT_USAGE"
fi

# --- the processes ------------------------------------------------------------
# Supervision: a process that exits with an error, dies of a signal or stays
# stopped (SIGSTOP, state T) for kFrozenAfter ends the flight; the launcher
# names it ("frozen", "killed by signal N", "exited with code N"). Whoever is
# left gets SIGTERM once the survivors had kStopGrace to notice, and SIGKILL
# kKillGrace later, named as hung. Nothing waits forever.
# Times in milliseconds (bash's EPOCHREALTIME: no process per poll).
kFrozenAfter=1000 kStopGrace=3000 kKillGrace=2000
# After a crash (kill -9, a signal) the survivors see the lost peer within the
# 1 s lease and flush what it had not sent (the rescue feed) before any
# SIGTERM; a frozen process is killed here and the others are stopped sooner.
kStopGraceAfterCrash=1800 kStopGraceAfterFreeze=500
declare -A pid_name=() exit_code=() frozen_since=() term_sent=()
pids=()
ms_now() { local t="${EPOCHREALTIME/./}"; now_ms=$((t / 1000)); }  # sets now_ms
secs() { printf '%d.%03d' "$(($1 / 1000))" "$(($1 % 1000))"; }
state_of() {  # sets proc_state: R, S, D, T, Z, ... from /proc (empty: gone), no subprocess
  local s=""; proc_state=""
  { read -r s < "/proc/$1/stat"; } 2>/dev/null || return 0
  s="${s##*) }"; proc_state="${s%% *}"
}
alive() { [[ -z "${exit_code[$1]:-}" ]] && kill -0 "$1" 2>/dev/null; }
cleanup() {  # stop everything now (Ctrl-C)
  for p in "${pids[@]}"; do alive "$p" && kill -TERM "$p" 2>/dev/null; done
  ms_now; local until=$((now_ms + 1000))
  while ms_now; ((now_ms < until)); do
    local any=0; for p in "${pids[@]}"; do kill -0 "$p" 2>/dev/null && any=1; done
    ((any)) || break; sleep 0.05
  done
  for p in "${pids[@]}"; do kill -0 "$p" 2>/dev/null && kill -KILL "$p" 2>/dev/null; done
  wait 2>/dev/null
}
interrupted=0
trap 'interrupted=1; say "interrupted: stopping every node"; cleanup; mark_failed "interrupted: fly.sh got SIGINT or SIGTERM and stopped every node"; exit "$FAHV_EXIT_INTERRUPTED"' INT TERM

net=(--flight-id "$flight_id")
((namespaced)) && net+=(--namespaced)
((${#peers[@]})) && net+=(--peers "${peers[@]}")
[[ -n "$discovery_server" ]] && net+=(--discovery-server "$discovery_server")
((multicast)) && net+=(--multicast)
[[ -n "$security" ]] && net+=(--security "$security")
common=(--config "$run_config" --gains "$out/gains.yaml" --domain "$domain" --case "$case_name"
        --controller "$controller" "${net[@]}" "${set_args[@]}")
[[ -n "$horizon" ]] && common+=(--horizon "$horizon")
((record)) && common+=(--with-recorder)
((${#wait_for[@]})) && common+=(--wait-for "${wait_for[@]}")

start() {  # start NAME CMD...: in the background, output to logs/NAME.log
  local name="$1"; shift
  reserve "$out/logs/$name.log"
  "$@" >> "$out/logs/$name.log" 2>&1 &  # appended: the reserve stays
  pids+=($!); pid_name[$!]="$name"
}

say "run folder $out"
say "flying $case_name with $controller on DDS domain $domain, flight $flight_id"
if [[ -z "$discovery_server" && ${#peers[@]} -eq 0 && $multicast -eq 0 ]]; then
  say "network: this host only (loopback, no multicast)"
else
  say "network:${peers[*]:+ peers ${peers[*]}}${discovery_server:+ discovery server $discovery_server}$( ((multicast)) && printf ' multicast')"
fi
[[ -n "$security" ]] && say "DDS-Security: $security (authenticated, encrypted, per-node permissions)"
t0=$(date +%s.%N)
if ((record)) && wanted recorder_node; then
  start recorder_node "$recorder" --domain "$domain" --out "$out/recording.mcap" --bag-metadata \
    --last-step "$last_step" --lookahead "$lookahead" "${net[@]}"
fi
wanted reference_node && start reference_node "$build/bin/reference_node" "${common[@]}"
wanted controller_node && start controller_node "$build/bin/controller_node" "${common[@]}"
if wanted plant_node; then
  # The plant's progress lines go to the terminal and to its log.
  plant_extra=()
  ((trace)) && plant_extra=(--trace "$out/trace.csv")
  reserve "$out/logs/plant_node.log"
  "$build/bin/plant_node" "${common[@]}" --summary-json "$out/summary.json" \
    --summary-txt "$out/summary.txt" "${plant_extra[@]}" \
    > >(tee -a "$out/logs/plant_node.log") 2>&1 &
  pids+=($!); pid_name[$!]="plant_node"
fi
((${#pids[@]})) || { mark_failed "never flown: --only '$only' starts no node"; die "--only '$only' starts no node"; }

failed="" failed_code=0 failed_why="" stop_at="" kill_at="" plant_done_at=""
fail() {  # fail NAME CODE WHY [GRACE]: the first failure names the flight's end
  [[ -n "$failed" ]] && return
  failed="$1" failed_code="$2" failed_why="$3"
  say "$1 $3: stopping the flight"
  ms_now; stop_at=$((now_ms + ${4:-$kStopGrace}))
}
while :; do
  any_alive=0
  ms_now; t=$now_ms
  for p in "${pids[@]}"; do
    [[ -n "${exit_code[$p]:-}" ]] && continue
    state_of "$p"; st=$proc_state
    if [[ -n "$st" && "$st" != Z ]]; then
      any_alive=1
      if [[ "$st" == T || "$st" == t ]]; then
        [[ -n "${frozen_since[$p]:-}" ]] || frozen_since[$p]="$t"
        if ((t >= frozen_since[$p] + kFrozenAfter)); then
          # A stopped process never exits by itself: it is the cause.
          fail "${pid_name[$p]}" "$FAHV_EXIT_PEER_LOST" "(pid $p) is frozen (stopped, state T, for $(secs "$kFrozenAfter") s)" "$kStopGraceAfterFreeze"
          kill -KILL "$p" 2>/dev/null
        fi
      else
        unset "frozen_since[$p]"
      fi
      continue
    fi
    wait "$p"; code=$?
    exit_code[$p]=$code
    [[ "${pid_name[$p]}" == plant_node ]] && plant_done_at="$t"
    if ((code != 0)); then
      if [[ -n "${frozen_since[$p]:-}" ]]; then
        :  # killed here because it was frozen
      elif ((code > 128 && code != FAHV_EXIT_INTERRUPTED)); then
        fail "${pid_name[$p]}" "$code" "(pid $p) crashed or was killed (signal $((code - 128)))" "$kStopGraceAfterCrash"
      elif ((code == FAHV_EXIT_PEER_LOST)) && [[ -z "$failed" ]]; then
        # It reacted to another process: give a crash or a freeze there the
        # time to show (the others' leases expire within ~1 s) before blaming it.
        [[ -n "${lost_at:-}" ]] || lost_at=$((t + 1200)) lost_name="${pid_name[$p]}" lost_pid="$p"
      elif [[ -z "${term_sent[$p]:-}" ]]; then
        fail "${pid_name[$p]}" "$code" "(pid $p) exited with code $code"
      fi
    fi
  done
  ((any_alive)) || break
  if [[ -n "${lost_at:-}" && -z "$failed" ]] && ((t >= lost_at)); then
    fail "$lost_name" "$FAHV_EXIT_PEER_LOST" "(pid $lost_pid) lost a peer (exit code $FAHV_EXIT_PEER_LOST)"
  fi
  # After a normal end of the plant, the others have kStopGrace to leave.
  if [[ -z "$failed" && -n "$plant_done_at" && -z "$stop_at" ]]; then
    stop_at=$((plant_done_at + kStopGrace))
  fi
  if [[ -n "$stop_at" && -z "$kill_at" ]] && ((t >= stop_at)); then
    for p in "${pids[@]}"; do
      if alive "$p"; then
        say "${pid_name[$p]} (pid $p) still running: SIGTERM"
        term_sent[$p]=1; kill -TERM "$p" 2>/dev/null
      fi
    done
    kill_at=$((t + kKillGrace))
  fi
  if [[ -n "$kill_at" ]] && ((t >= kill_at)); then
    for p in "${pids[@]}"; do
      if alive "$p"; then
        say "${pid_name[$p]} (pid $p) hung: still running $(secs "$kKillGrace") s after SIGTERM: SIGKILL"
        [[ -n "$failed" ]] || failed="${pid_name[$p]}" failed_code="$FAHV_EXIT_PEER_LOST" failed_why="(pid $p) hung at shutdown"
        kill -KILL "$p" 2>/dev/null
      fi
    done
    kill_at=$((t + 3600000))
  fi
  sleep 0.05
done
t1=$(date +%s.%N)
trap - INT TERM

# Every process is gone. A blame still pending (every node ended within the
# grace above, e.g. all timed out at start-up) and any other non-zero exit
# not accounted for end the flight as failed: fly.sh exits 0 only when every
# process it started exited 0 (a node stopped by the launcher's own SIGTERM
# at the end of a finished flight excepted).
if [[ -z "$failed" && -n "${lost_at:-}" ]]; then
  fail "$lost_name" "$FAHV_EXIT_PEER_LOST" "(pid $lost_pid) lost a peer or timed out waiting for one"
fi
if [[ -z "$failed" ]]; then
  for p in "${pids[@]}"; do
    code="${exit_code[$p]:-}"
    [[ -z "$code" || "$code" == 0 ]] && continue
    [[ -n "${term_sent[$p]:-}" && ( "$code" == "$FAHV_EXIT_INTERRUPTED" || "$code" == 143 ) ]] && continue
    fail "${pid_name[$p]}" "$code" "(pid $p) exited with code $code"
    break
  done
fi
if [[ -z "$failed" ]] && wanted plant_node && [[ ! -f "$out/summary.json" ]]; then
  fail plant_node "$FAHV_EXIT_PEER_LOST" "ended without a summary (the flight did not finish)"
fi

# A node refusing its inputs (code USAGE) has flown nothing: no export, no plots.
started=1
if [[ -n "$failed" ]]; then
  # The cause in the node's own words: its last line that says what went wrong
  # (a failed write names its file and the system's reason, e.g. "No space left
  # on device").
  cause=$(grep -E "error|fail|lost|missing|silent|timed out|timeout|intruder|watchdog|refus|no (publisher|subscriber)|cannot|No space" \
    "$out/logs/$failed.log" 2>/dev/null | tail -1 | cut -c1-2000)
  if ((failed_code == FAHV_EXIT_USAGE)); then
    started=0
    line="never flown: $failed refused its inputs (code $failed_code, logs/$failed.log)"
  else
    line="failed: $failed $failed_why (exit code $failed_code, logs/$failed.log)"
  fi
  if [[ -n "$cause" ]]; then mark_failed "$line" "cause: $cause"; else mark_failed "$line"; fi
  say "FAILED: $failed $failed_why (exit code $failed_code); last lines of its log:"
  tail -5 "$out/logs/$failed.log" | sed 's/^/  /' >&2
  for n in plant_node reference_node controller_node recorder_node; do
    [[ -f "$out/logs/$n.log" && "$n" != "$failed" ]] && grep -m1 -E "lost|missing|silent|error|intruder|watchdog" "$out/logs/$n.log" | sed "s/^/  /"
  done
fi

# --- recording, CSVs, plots ---------------------------------------------------
if ((record && started)) && [[ -f "$out/recording.mcap" ]]; then
  bag="$build/bin/fahv_bag"
  if [[ -x "$bag" ]]; then
    "$bag" info "$out/recording.mcap" > "$out/recording_info.txt" 2>&1 || true
    if "$bag" export "$out/recording.mcap" --csv "$out/csv" > "$out/logs/export.log" 2>&1; then
      if ((plots)) && "$repo/scripts/plot_run.sh" "$out" > "$out/logs/plots.log" 2>&1; then
        say "plots in $out/plots"
      elif ((plots)); then
        say "plotting failed (log: $out/logs/plots.log)"
      fi
    else
      say "export failed (log: $out/logs/export.log)"
    fi
  fi
fi

# Observers that did not keep up lost samples, never the flight: each node
# names them ("slow observer: ..."); they go into observers.txt and the summary.
slow=$(grep -h "slow observer:" "$out/logs/plant_node.log" "$out/logs/reference_node.log" \
  "$out/logs/controller_node.log" 2>/dev/null || true)
if [[ -n "$slow" ]]; then
  printf '%s\n' "$slow" > "$out/observers.txt"
  if [[ -f "$out/summary.txt" ]]; then
    { printf '  slow observers (they lost samples; the flight did not wait for them):\n'
      sed 's/^/    /' <<< "$slow"; } >> "$out/summary.txt"
  fi
fi

if [[ -f "$out/summary.txt" ]]; then
  cat "$out/summary.txt"
  awk -v a="$t0" -v b="$t1" 'BEGIN { printf "  launcher wall time     %.3f s (start-up, run and shutdown)\n", b - a }'
fi
say "run folder $out"
[[ -z "$failed" ]] || exit "$failed_code"
rm -f "$out/FAILED"
exit "$FAHV_EXIT_OK"
