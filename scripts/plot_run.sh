#!/usr/bin/env bash
# Plots one fahvsim run from the CSVs that `fahv_bag export RUN.mcap --csv RUN_DIR/csv`
# writes: the paper's Figures 2-7 and the ASMC internals, as PNG and SVG.
#
#   scripts/plot_run.sh RUN_DIR
#
# Reads  RUN_DIR/csv/fahv_plant_state.csv, fahv_reference.csv, fahv_control.csv
# Writes RUN_DIR/plots/{velocity,altitude,velocity_error,altitude_error,angles,
#        inputs,sliding_surface,rho_hat}.{png,svg}
# Tracking errors join plant and reference rows on equal `step` values (the
# reference node may publish step k+1 before the plant publishes step k).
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

# Column number of header NAME in CSV FILE (exact match), or a clear error.
col() {
  local n
  n=$(head -n 1 "$1" | tr -d '\r' | awk -F, -v name="$2" '{for (i = 1; i <= NF; ++i) if ($i == name) { print i; exit }}')
  [[ -n $n ]] || die "the CSV file '$1' has no column '$2'."
  printf '%s' "$n"
}

work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

# plant joined with reference on step: t V V_ref h h_ref alpha theta
awk -F, -v rs="$(col "$reference" step)" -v rv="$(col "$reference" 'r.V_ref [ft/s]')" \
    -v rh="$(col "$reference" 'r.h_ref [ft]')" \
    -v ps="$(col "$plant" step)" -v pt="$(col "$plant" 't [s]')" -v pv="$(col "$plant" 'x.V [ft/s]')" \
    -v ph="$(col "$plant" 'x.h [ft]')" -v pa="$(col "$plant" 'x.alpha [rad]')" -v pth="$(col "$plant" 'x.theta [rad]')" '
  NR == FNR { if (FNR > 1) { vref[$rs] = $rv; href[$rs] = $rh }; next }
  FNR > 1 && ($ps in vref) { print $pt, $pv, vref[$ps], $ph, href[$ps], $pa, $pth }
' "$reference" "$plant" > "$work/tracking.dat"
[[ -s $work/tracking.dat ]] || die "no plant row of '$plant' has a reference row with the same step in '$reference'."

# control: t Phi delta_e s1 s2 rho_hat
awk -F, -v ct="$(col "$control" 't [s]')" -v cp="$(col "$control" 'u.Phi [-]')" \
    -v cd="$(col "$control" 'u.delta_e [rad]')" -v c1="$(col "$control" 's.s1 [-]')" \
    -v c2="$(col "$control" 's.s2 [-]')" -v cr="$(col "$control" 'rho_hat [-]')" '
  FNR > 1 { print $ct, $cp, $cd, $c1, $c2, $cr }
' "$control" > "$work/control.dat"

mkdir -p "$plot_dir"
for fmt in png svg; do
  gnuplot -e "fmt='$fmt'; tracking='$work/tracking.dat'; control='$work/control.dat'; outdir='$plot_dir'" \
    "$here/plots/run_plots.gp" || die "gnuplot failed writing $fmt plots into '$plot_dir'."
done
printf 'plot_run.sh: wrote %s\n' "$(cd "$plot_dir" && ls ./*.png ./*.svg | tr '\n' ' ')"
