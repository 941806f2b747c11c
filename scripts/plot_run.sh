#!/usr/bin/env bash
# Plots one fahvsim run from the CSVs that `fahv_bag export RUN.mcap --csv RUN_DIR/csv`
# writes, in the layout of the paper's Figures 2-7, plus the ASMC internals, as PNG and SVG.
#
#   scripts/plot_run.sh RUN_DIR
#
# Reads  RUN_DIR/csv/fahv_plant_state.csv, fahv_reference.csv, fahv_control.csv;
#        RUN_DIR/gains.yaml (x_trim) and RUN_DIR/summary.json (case, controller) if present.
# Writes RUN_DIR/plots/NAME.{png,svg}, NAME one of
#   velocity         (a) dV = V - V(0) against the step command and the prefiltered
#                    reference r, both as change from trim; (b) the error V - V_ref
#   altitude         the same for h
#   angles           alpha and gamma = theta - alpha [deg]
#   inputs           Phi and delta_e [deg]
#   sliding_surface  s1, s2
#   rho_hat          the adaptive gain estimate
# Every title names the case and the controller: summary.json's "case" and
# "controller", else the control CSV's controller column, else "unknown".
# The trim is gains.yaml's x_trim if present, else the first plant sample (the
# plant starts at x_trim). Tracking errors join plant and reference rows on equal
# `step` values (the reference node may publish step k+1 before the plant
# publishes step k).
set -euo pipefail

die() { printf 'plot_run.sh: %s\n' "$*" >&2; exit 1; }

[[ $# -eq 1 ]] || die "usage: scripts/plot_run.sh RUN_DIR (expects RUN_DIR/csv/*.csv from fahv_bag export)"
run_dir=$1
csv_dir=$run_dir/csv
plot_dir=$run_dir/plots
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
command -v gnuplot >/dev/null || die "gnuplot is not installed (apt-get install gnuplot-nox)."

plant=$csv_dir/fahv_plant_state.csv
reference=$csv_dir/fahv_reference.csv
control=$csv_dir/fahv_control.csv
for f in "$plant" "$reference" "$control"; do
  [[ -f $f ]] || die "missing CSV file '$f' (run: fahv_bag export RUN.mcap --csv $csv_dir)."
  [[ $(wc -l < "$f") -ge 2 ]] || die "the CSV file '$f' has no data rows."
done

# Column number of header NAME in CSV FILE (exact match), or nothing.
find_col() {
  head -n 1 "$1" | tr -d '\r' | awk -F, -v name="$2" '{for (i = 1; i <= NF; ++i) if ($i == name) { print i; exit }}'
}
# Column number of header NAME in CSV FILE, or a clear error.
col() {
  local n
  n=$(find_col "$1" "$2")
  [[ -n $n ]] || die "the CSV file '$1' has no column '$2'."
  printf '%s' "$n"
}

# --- case and controller, for the titles ----------------------------------------
# "key": "value" of a flat JSON object (summary.json is one key a line).
json_string() {
  sed -n 's/^[[:space:]]*"'"$2"'"[[:space:]]*:[[:space:]]*"\([^"]*\)".*$/\1/p' "$1" | head -n 1
}
case_name="" controller=""
if [[ -f $run_dir/summary.json ]]; then
  case_name=$(json_string "$run_dir/summary.json" case)
  controller=$(json_string "$run_dir/summary.json" controller)
fi
if [[ -z $controller ]]; then
  cc=$(find_col "$control" 'controller [-]')
  [[ -n $cc ]] && controller=$(awk -F, -v c="$cc" 'NR == 2 { gsub(/"|\r/, "", $c); print $c; exit }' "$control")
fi
# Only plain names reach gnuplot: letters, digits, . _ + - (anything else becomes ?).
label() { local v; v=$(printf '%s' "$1" | tr -c 'A-Za-z0-9._+-' '?'); printf '%s' "${v:-unknown}"; }
case_name=$(label "$case_name")
controller=$(label "$controller")
# The same for gnuplot's enhanced text, where _ would start a subscript.
enhanced() { printf '%s' "${1//_/\\_}"; }

work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

# --- trim: gains.yaml x_trim (h, V, ...) or the first plant sample ---------------
h0="" V0="" trim_from=""
if [[ -f $run_dir/gains.yaml ]]; then
  read -r h0 V0 < <(sed -n 's/^x_trim:[[:space:]]*\[\([^]]*\)\].*$/\1/p' "$run_dir/gains.yaml" |
                    awk -F, '{ gsub(/ /, ""); print $1, $2; exit }') || true
  [[ -n $h0 && -n $V0 ]] || die "'$run_dir/gains.yaml' has no readable x_trim: [h, V, ...] line."
  trim_from="x_trim of $run_dir/gains.yaml"
fi
# One assignment a line: the status of `a=$(x) b=$(y)` is that of y only, and a
# missing column must stop the script (`col` exits its subshell).
ps=$(col "$plant" step)
pt=$(col "$plant" 't [s]')
pv=$(col "$plant" 'x.V [ft/s]')
ph=$(col "$plant" 'x.h [ft]')
pa=$(col "$plant" 'x.alpha [rad]')
pth=$(col "$plant" 'x.theta [rad]')
if [[ -z $trim_from ]]; then
  read -r h0 V0 < <(awk -F, -v ps="$ps" -v ph="$ph" -v pv="$pv" '
    FNR > 1 && (!seen || $ps + 0 < best) { seen = 1; best = $ps + 0; h = $ph; v = $pv }
    END { print h, v }' "$plant")
  trim_from="the first plant sample of $plant"
fi
number='^[-+]?([0-9]+[.]?[0-9]*|[.][0-9]+)([eE][-+]?[0-9]+)?$'
[[ $h0 =~ $number && $V0 =~ $number ]] || die "the trim read from $trim_from is not numeric (h0 '$h0', V0 '$V0')."
read -r h0 V0 < <(awk -v h="$h0" -v v="$V0" 'BEGIN { printf "%.10g %.10g\n", h, v }')

# --- plant joined with reference on step ----------------------------------------
# t  dV dV_ref dV_cmd  e_V  dh dh_ref dh_cmd  e_h  alpha_deg gamma_deg
rs=$(col "$reference" step)
rv=$(col "$reference" 'r.V_ref [ft/s]')
rh=$(col "$reference" 'r.h_ref [ft]')
cv=$(col "$reference" 'command.V_cmd [ft/s]')
ch=$(col "$reference" 'command.h_cmd [ft]')
awk -F, -v rs="$rs" -v rv="$rv" -v rh="$rh" -v cv="$cv" -v ch="$ch" \
    -v ps="$ps" -v pt="$pt" -v pv="$pv" -v ph="$ph" -v pa="$pa" -v pth="$pth" -v V0="$V0" -v h0="$h0" '
  BEGIN { deg = 45.0 / atan2(1, 1) }
  NR == FNR { if (FNR > 1) { vref[$rs] = $rv; href[$rs] = $rh; vcmd[$rs] = $cv; hcmd[$rs] = $ch }; next }
  FNR > 1 && ($ps in vref) {
    printf "%.10g %.10g %.10g %.10g %.10g %.10g %.10g %.10g %.10g %.10g %.10g\n", $pt,
      $pv - V0, vref[$ps] - V0, vcmd[$ps] - V0, $pv - vref[$ps],
      $ph - h0, href[$ps] - h0, hcmd[$ps] - h0, $ph - href[$ps],
      $pa * deg, ($pth - $pa) * deg
  }
' "$reference" "$plant" > "$work/tracking.dat"
[[ -s $work/tracking.dat ]] || die "no plant row of '$plant' has a reference row with the same step in '$reference'."

# --- control: t Phi delta_e_deg s1 s2 rho_hat --------------------------------------
ct=$(col "$control" 't [s]')
cp=$(col "$control" 'u.Phi [-]')
cd=$(col "$control" 'u.delta_e [rad]')
c1=$(col "$control" 's.s1 [-]')
c2=$(col "$control" 's.s2 [-]')
cr=$(col "$control" 'rho_hat [-]')
awk -F, -v ct="$ct" -v cp="$cp" -v cd="$cd" -v c1="$c1" -v c2="$c2" -v cr="$cr" '
  BEGIN { deg = 45.0 / atan2(1, 1) }
  FNR > 1 { printf "%.10g %.10g %.10g %.10g %.10g %.10g\n", $ct, $cp, $cd * deg, $c1, $c2, $cr }
' "$control" > "$work/control.dat"

mkdir -p "$plot_dir"
printf 'plot_run.sh: %s, controller %s; trim V0 = %s ft/s, h0 = %s ft (%s)\n' \
  "$case_name" "$controller" "$V0" "$h0" "$trim_from"
for fmt in png svg; do
  gnuplot -e "fmt='$fmt'; tracking='$work/tracking.dat'; control='$work/control.dat'; outdir='$plot_dir'; case_name='$(enhanced "$case_name")'; controller='$(enhanced "$controller")'" \
    "$here/plots/run_plots.gp" || die "gnuplot failed writing $fmt plots into '$plot_dir'."
done
printf 'plot_run.sh: wrote %s\n' "$(cd "$plot_dir" && ls ./*.png ./*.svg | tr '\n' ' ')"
