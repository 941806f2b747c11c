# gnuplot script for scripts/plot_run.sh, in the layout of the paper's Figures 2-7.
# Variables (set with -e):
#   fmt         "png" or "svg"
#   tracking    data file: t dV dV_ref dV_cmd e_V dh dh_ref dh_cmd e_h alpha_deg gamma_deg
#               (changes from trim; plant joined with reference on step)
#   control     data file: t Phi delta_e_deg s1 s2 rho_hat
#   outdir      output folder
#   case_name   e.g. "case1" (plain name, no enhanced-text markup)
#   controller  e.g. "asmc"
# Text is UTF-8 (Greek letters render the same in pngcairo and svg); legends sit
# below the data area so they never cover the curves.
set encoding utf8
font_spec = "DejaVu Sans,11"
term(w, h) = (fmt eq "png") ? \
  sprintf("set terminal pngcairo size %d,%d enhanced font '%s'", w, h, font_spec) : \
  sprintf("set terminal svg size %d,%d enhanced font '%s' background '#ffffff'", w, h, font_spec)
out(name) = outdir . "/" . name . "." . fmt
# "Velocity — case1, controller asmc"
heading(what) = what . " — " . case_name . ", controller " . controller

set grid
key_below = "set key outside below center horizontal maxrows 1 reverse Left samplen 3"
eval key_below
set xlabel "t [s]"
set format y "%g"
set lmargin 12
# The key row clear of the time-axis label.
set xlabel offset 0, 0.4
# Room above and below the curves, so a command at its final value is not hidden by the border.
set offsets 0, 0, graph 0.06, graph 0.06

# (The reference r is drawn last, dashed over the response, so that it stays
# visible where the two coincide.)
# One figure an output, two panels side by side as in the paper's Figs 2 and 5:
# (a) the change from trim against the step command and the prefiltered
# reference r, (b) the tracking error, on the same time axis. Side by side rather
# than separate files, so that an error peak is read against the part of the
# manoeuvre that causes it.
eval term(1400, 560)

set output out("velocity")
set multiplot layout 1,2 title heading("Velocity") font ",13"
set title "(a) change from trim ΔV = V − V(0): command, reference r, response"
set ylabel "ΔV [ft/s]"
plot tracking using 1:4 with steps lw 2 dt 3 lc rgb "#000000" title "command ΔV_{cmd}", \
     tracking using 1:2 with lines lw 2 lc rgb "#1f77b4" title "response ΔV", \
     tracking using 1:3 with lines lw 2 dt 2 lc rgb "#d62728" title "reference ΔV_{ref}"
set title "(b) velocity tracking error"
set ylabel "V − V_{ref} [ft/s]"
plot tracking using 1:5 with lines lw 2 lc rgb "#1f77b4" title "V − V_{ref}"
unset multiplot

set output out("altitude")
set multiplot layout 1,2 title heading("Altitude") font ",13"
set title "(a) change from trim Δh = h − h(0): command, reference r, response"
set ylabel "Δh [ft]"
plot tracking using 1:8 with steps lw 2 dt 3 lc rgb "#000000" title "command Δh_{cmd}", \
     tracking using 1:6 with lines lw 2 lc rgb "#1f77b4" title "response Δh", \
     tracking using 1:7 with lines lw 2 dt 2 lc rgb "#d62728" title "reference Δh_{ref}"
set title "(b) altitude tracking error"
set ylabel "h − h_{ref} [ft]"
plot tracking using 1:9 with lines lw 2 lc rgb "#1f77b4" title "h − h_{ref}"
unset multiplot

eval term(1000, 600)

# Attitude: angle of attack and flight-path angle gamma = theta - alpha
set output out("angles")
set title heading("Angle of attack α and flight-path angle γ = θ − α") font ",13"
set ylabel "angle [deg]"
plot tracking using 1:10 with lines lw 2 lc rgb "#1f77b4" title "α", \
     tracking using 1:11 with lines lw 2 lc rgb "#2ca02c" title "γ = θ − α"

# Inputs: fuel equivalence ratio and elevator deflection
eval term(1000, 750)
set output out("inputs")
set multiplot layout 2,1 title heading("Control inputs") font ",13"
# One curve a panel, named by the panel title and the axis label: no key, and the
# time axis labelled once, at the bottom.
unset key
unset xlabel
set title "fuel equivalence ratio Φ" font ",11"
set ylabel "Φ [-]"
plot control using 1:2 with lines lw 2 lc rgb "#1f77b4" title "Φ"
set xlabel "t [s]"
set title "elevator deflection δ_e" font ",11"
set ylabel "δ_e [deg]"
plot control using 1:3 with lines lw 2 lc rgb "#ff7f0e" title "δ_e"
unset multiplot
eval key_below

eval term(1000, 600)

# Sliding surface s(t), both components
set output out("sliding_surface")
set title heading("Sliding surface s(t)") font ",13"
set ylabel "s [-]"
plot control using 1:4 with lines lw 2 lc rgb "#1f77b4" title "s_1", \
     control using 1:5 with lines lw 2 lc rgb "#d62728" title "s_2"

# Adaptive gain estimate (rho with a combining circumflex, U+0302)
set output out("rho_hat")
set title heading("Adaptive gain estimate ρ̂(t)") font ",13"
set ylabel "ρ̂ [-]"
unset key
plot control using 1:6 with lines lw 2 lc rgb "#1f77b4" title "adaptive gain ρ̂"
set output
