# gnuplot script for scripts/plot_run.sh. Variables (set with -e):
#   fmt       "png" or "svg"
#   tracking  data file: t V V_ref h h_ref alpha theta (plant joined with reference on step)
#   control   data file: t Phi delta_e s1 s2 rho_hat
#   outdir    output folder
if (fmt eq "png") { set terminal pngcairo size 900,600 enhanced font "Sans,11" } else { set terminal svg size 900,600 enhanced font "Sans,11" }
set grid
set key top right
set xlabel "t [s]"
rad2deg = 180.0 / pi
out(name) = outdir . "/" . name . "." . fmt

# Figure 2: velocity and its reference
set output out("velocity")
set title "Velocity V and reference V_{ref}"
set ylabel "V [ft/s]"
plot tracking using 1:2 with lines lw 2 title "V", tracking using 1:3 with lines lw 2 dt 2 title "V_{ref}"

# Figure 3: altitude and its reference
set output out("altitude")
set title "Altitude h and reference h_{ref}"
set ylabel "h [ft]"
plot tracking using 1:4 with lines lw 2 title "h", tracking using 1:5 with lines lw 2 dt 2 title "h_{ref}"

# Figure 4: velocity tracking error
set output out("velocity_error")
set title "Velocity tracking error V - V_{ref}"
set ylabel "V - V_{ref} [ft/s]"
plot tracking using 1:($2 - $3) with lines lw 2 title "V - V_{ref}"

# Figure 5: altitude tracking error
set output out("altitude_error")
set title "Altitude tracking error h - h_{ref}"
set ylabel "h - h_{ref} [ft]"
plot tracking using 1:($4 - $5) with lines lw 2 title "h - h_{ref}"

# Figure 6: angle of attack and flight-path angle gamma = theta - alpha
set output out("angles")
set title "Angle of attack {/Symbol a} and flight-path angle {/Symbol g} = {/Symbol q} - {/Symbol a}"
set ylabel "angle [deg]"
plot tracking using 1:($6 * rad2deg) with lines lw 2 title "{/Symbol a}", \
     tracking using 1:(($7 - $6) * rad2deg) with lines lw 2 title "{/Symbol g}"

# Figure 7: inputs, fuel equivalence ratio and elevator deflection
set output out("inputs")
set multiplot layout 2,1 title "Control inputs"
set title ""
set ylabel "{/Symbol F} [-]"
plot control using 1:2 with lines lw 2 title "{/Symbol F}"
set ylabel "{/Symbol d}_e [deg]"
plot control using 1:($3 * rad2deg) with lines lw 2 title "{/Symbol d}_e"
unset multiplot

# Sliding surface s(t), both components
set output out("sliding_surface")
set title "Sliding surface s(t)"
set ylabel "s [-]"
plot control using 1:4 with lines lw 2 title "s_1", control using 1:5 with lines lw 2 title "s_2"

# Adaptive gain estimate
set output out("rho_hat")
set title "Adaptive gain estimate {/Symbol r}\\^(t)"
set ylabel "{/Symbol r}\\^ [-]"
plot control using 1:6 with lines lw 2 title "{/Symbol r}\\^"
set output
