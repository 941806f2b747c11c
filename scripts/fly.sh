#!/usr/bin/env bash
# fly.sh: one distributed fahvsim run. Every node is its own process on one DDS
# domain; the run folder collects the configuration used, the gains, the
# recording, CSVs, plots and the summary.
#
#   scripts/fly.sh case1|case2 [--controller asmc|asmc_integral|baseline] [--config FILE]
#                  [--domain N] [--out DIR] [--horizon S] [--no-record] [--no-plots] [--trace]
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
usage() { sed -n '6,7p' "${BASH_SOURCE[0]}" | sed 's/^# \{0,1\}//'; }

case_name="" controller="" config="$repo/config/sim.yaml" domain="${ROS_DOMAIN_ID:-0}"
out="" horizon="" record=1 plots=1 trace=0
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
    -h|--help) usage; exit 0 ;;
    *) usage >&2; die "unknown argument '$1'" ;;
  esac
  shift
done
[[ -n "$case_name" ]] || { usage >&2; die "name the case: case1 or case2"; }
[[ -f "$config" ]] || die "configuration file '$config' does not exist"
[[ "$domain" =~ ^[0-9]+$ ]] && ((domain <= 232)) || die "--domain '$domain': expected 0..232"
for exe in plant_node/plant_node reference_node/reference_node controller_node/controller_node \
           synthesis_tool/synthesis_tool tools/config/fahv_config; do
  [[ -x "$build/$exe" ]] || die "$build/$exe is missing: run scripts/setup.sh first"
done
fahv_config="$build/tools/config/fahv_config"
eval "$("$fahv_config" exit-codes)" || die "cannot read the exit-code table from $fahv_config"
# The whole run configuration is checked before anything is created.
"$fahv_config" check "$config" || exit "$FAHV_EXIT_USAGE"
recorder="$build/recorder_node/recorder_node"
if ((record)) && [[ ! -x "$recorder" ]]; then
  say "recorder_node is not built: running without a recording"
  record=0
fi
if [[ -z "$controller" ]]; then
  controller="$("$fahv_config" get "$config" controller.name)" || exit "$FAHV_EXIT_USAGE"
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

# The configuration used, self-contained: sim.yaml points at the copies.
"$fahv_config" snapshot "$config" "$out/config" || exit "$FAHV_EXIT_USAGE"
run_config="$out/config/sim.yaml"
vehicle="$out/config/vehicle.yaml"
design="$out/config/design.yaml"

# --- gains: synthesize when missing or stale ----------------------------------
synth="$build/synthesis_tool/synthesis_tool"
cache="$build/gains/gains.yaml"
mkdir -p "$build/gains"
if "$synth" --check-fresh "$cache" --vehicle "$vehicle" --design "$design" >/dev/null 2>&1; then
  say "gains up to date ($cache)"
else
  say "synthesizing gains (missing or stale)"
  "$synth" --vehicle "$vehicle" --design "$design" --out "$cache" > "$out/logs/synthesis_tool.log" 2>&1
  code=$?
  if ((code != 0)); then
    tail -20 "$out/logs/synthesis_tool.log" >&2
    printf 'fly: error: synthesis_tool failed with code %d (log: %s)\n' "$code" "$out/logs/synthesis_tool.log" >&2
    exit "$code"
  fi
  grep -E "r\*|eig\(Am\)|residual" "$out/logs/synthesis_tool.log" | head -8 | sed 's/^/  /'
fi
cp "$cache" "$out/gains.yaml"

# --- the processes ------------------------------------------------------------
declare -A pid_name=()
pids=()
cleanup() {
  for p in "${pids[@]}"; do kill -TERM "$p" 2>/dev/null; done
  sleep 0.5
  for p in "${pids[@]}"; do kill -KILL "$p" 2>/dev/null; done
  wait 2>/dev/null
}
interrupted=0
trap 'interrupted=1; say "interrupted: stopping every node"; cleanup; exit "$FAHV_EXIT_INTERRUPTED"' INT TERM

common=(--config "$run_config" --gains "$out/gains.yaml" --domain "$domain" --case "$case_name"
        --controller "$controller")
[[ -n "$horizon" ]] && common+=(--horizon "$horizon")
((record)) && common+=(--with-recorder)

start() {  # start NAME CMD...: in the background, output to logs/NAME.log
  local name="$1"; shift
  "$@" > "$out/logs/$name.log" 2>&1 &
  pids+=($!); pid_name[$!]="$name"
}

say "run folder $out"
say "flying $case_name with $controller on DDS domain $domain"
t0=$(date +%s.%N)
if ((record)); then
  start recorder_node "$recorder" --domain "$domain" --out "$out/recording.mcap"
fi
start reference_node "$build/reference_node/reference_node" "${common[@]}"
start controller_node "$build/controller_node/controller_node" "${common[@]}"
# The plant's progress lines go to the terminal and to its log.
plant_extra=()
((trace)) && plant_extra=(--trace "$out/trace.csv")
"$build/plant_node/plant_node" "${common[@]}" --summary-json "$out/summary.json" \
  --summary-txt "$out/summary.txt" "${plant_extra[@]}" \
  > >(tee "$out/logs/plant_node.log") 2>&1 &
pids+=($!); pid_name[$!]="plant_node"

failed="" failed_code=0 stop_at=""
declare -A exit_code=()
while :; do
  alive=0
  for p in "${pids[@]}"; do
    [[ -n "${exit_code[$p]:-}" ]] && continue
    if kill -0 "$p" 2>/dev/null; then alive=1; continue; fi
    wait "$p"; code=$?
    exit_code[$p]=$code
    if ((code != 0)) && [[ -z "$failed" ]]; then
      failed="${pid_name[$p]}" failed_code=$code
      # The others notice a lost peer within 2 s; stop whoever is left after 5 s.
      stop_at=$(( $(date +%s) + 5 ))
    fi
  done
  ((alive)) || break
  if [[ -n "$stop_at" ]] && (( $(date +%s) >= stop_at )); then
    for p in "${pids[@]}"; do [[ -n "${exit_code[$p]:-}" ]] || kill -TERM "$p" 2>/dev/null; done
    stop_at=$(( $(date +%s) + 2 ))
  fi
  sleep 0.1
done
t1=$(date +%s.%N)
trap - INT TERM

if [[ -n "$failed" ]]; then
  say "FAILED: $failed exited with code $failed_code; last lines of its log:"
  tail -5 "$out/logs/$failed.log" | sed 's/^/  /' >&2
  for n in plant_node reference_node controller_node recorder_node; do
    [[ -f "$out/logs/$n.log" && "$n" != "$failed" ]] && grep -m1 -E "lost|missing|silent|error" "$out/logs/$n.log" | sed "s/^/  /"
  done
fi

# --- recording, CSVs, plots ---------------------------------------------------
if ((record)) && [[ -f "$out/recording.mcap" ]]; then
  bag="$build/tools/bag/fahv_bag"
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

if [[ -f "$out/summary.txt" ]]; then
  cat "$out/summary.txt"
  awk -v a="$t0" -v b="$t1" 'BEGIN { printf "  launcher wall time     %.3f s (start-up, run and shutdown)\n", b - a }'
fi
say "run folder $out"
[[ -z "$failed" ]] || exit "$failed_code"
exit "$FAHV_EXIT_OK"
