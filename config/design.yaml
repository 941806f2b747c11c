# fahvsim controller design: the inputs of synthesis_tool besides the vehicle
# (method.md §3-6). Every key is required; unknown keys are errors.
schema: fahvsim.design/1

# Trim (method.md §3): level flight by default, theta = alpha + gamma, Q = 0, eta_dot = 0.
trim:
  h_ft: 85000.0           # ft, altitude (paper, Table 1)
  V_ft_s: 7702.0808       # ft/s, speed (paper, Table 1)
  gamma_deg: 0.0          # deg, flight-path angle
  initial_guess:          # Ipopt start; the objective picks the root nearest to it
    alpha_deg: 1.5
    Phi: 0.25
    delta_e_deg: 11.5
  bounds:
    alpha_deg: [-10.0, 10.0]
    Phi: [0.01, 1.5]        # fuel-to-air ratio, -
    delta_e_deg: [-30.0, 30.0]
  residual_tolerance: 1.0e-9  # on ||Dx^-1 x_dot||_2, 1/s; the tool fails above it

# Scaling x_bar = x ./ state, u_bar = u ./ input: typical magnitudes of each
# deviation. The LQR, the LMI and every norm of the control law (Eq. 24) use
# the scaled coordinates. h and V set by the closed-loop study
# (docs/closed_loop_study.md): the scaling changes the LMI solution P, hence
# S = B^T P^-1 and the sliding dynamics; h 500 / V 5 cut the drift of x - xm
# along the sliding manifold in Case II from -7.6 ft/s (h 1000 / V 100) to -0.25 ft/s.
scaling:
  state:
    h: 500.0          # ft
    V: 5.0            # ft/s
    alpha: 0.01       # rad
    theta: 0.01       # rad
    Q: 0.01           # rad/s
    eta1: 1.0         # -
    eta1_dot: 10.0    # 1/s
    eta2: 1.0         # -
    eta2_dot: 10.0    # 1/s
  input:
    Phi: 0.1          # -
    delta_e: 0.1      # rad

# LQR of the reference model Am = A - B M (method.md §4): diagonal weights of
# the scaled state and input, all positive. Closed-loop study §7: h 3e7 (physical
# 120 /ft^2) and V 2.5e5 (1e4 /(ft/s)^2) give the rigid poles of Am at
# -4.73 +- 5.41i, -3.24 +- 0.22i and -476 1/s; the lag max |xm - r| in h on the
# prefiltered Case II command falls from about 150 ft (h 3e4, V 250) to about 75 ft.
# SB02OD alone misses the Riccati-residual check (1e-10) above ratios of about
# 1e5; Newton refinement (lqr.cpp) meets it unchanged.
lqr:
  state_weights: {h: 3.0e7, V: 2.5e5, alpha: 0.01, theta: 0.01, Q: 0.01, eta1: 0.01, eta1_dot: 0.01, eta2: 0.01, eta2_dot: 0.01}
  input_weights: {Phi: 1.0, delta_e: 1.0}

# Theorem 1 (method.md §5). r is the bound ||psi|| <= r ||e|| (scaled norm):
# either an absolute number (r: 0.05) or a fraction of the certified margin
# r* found by bisection (r: {fraction_of_margin: 0.5}, fraction in (0, 1)).
lmi:
  r: {fraction_of_margin: 0.5}
  bisection:
    initial_r: 1.0              # first r tried; doubled or halved to bracket r*
    relative_tolerance: 1.0e-3  # stop when r_hi/r_lo - 1 is below this
  feasibility_tolerance: 1.0e-7 # feasible iff margin t > tol * min(1, 1/r^2) and verified

# Adaptive law (Eq. 24-25). Set by the closed-loop study (the paper's
# (q, delta) = (2e7, 0.01) belong to its own scaling). Eq. 25 never stops
# integrating (the model mismatch psi is persistent), and the boundary-layer gain
# k = ||S|| ||e|| rho_hat / delta diverges on the 1 ms loop once k*dt nears ~2:
# q small and delta large keep k*dt <= 0.16 over 300 s at the uncertainty corners
# (0.20 at 600 s). q = 0.01 is still stable (10x margin); q = 1, delta = 1 is not.
adaptive:
  q: 0.001      # adaptive gain of d(rho_hat)/dt = q ||s|| ||S|| ||e||
  delta: 10.0   # boundary layer of s/(||s|| + delta)

# asmc_integral (optional section; the gains file gets its asmc_integral section
# only if this one is present): the same design on the tracking-error model
# augmented with zeta = integral of the [V, h] errors, e_a = [x - xm; zeta]
# (11 states). The LQR on (Abar, Bbar) = ([Am 0; C 0], [B; 0]) uses lqr's weights
# for the 9 plant states and these for zeta; Theorem 1's LMI on (Am_a, Bbar) uses
# lmi's bisection and tolerance with its own choice of r.
asmc_integral:
  scaling:                 # zeta_bar = zeta ./ scale (the scaled norms and the LMI)
    V_integral_ft: 5.0     # ft (= ft/s * s): the V scale times 1 s
    h_integral_ft_s: 500.0 # ft*s: the h scale times 1 s
  lqr_weights: {V_integral: 1.0, h_integral: 1.0}  # diag Q of zeta_bar
  lmi:
    r: {fraction_of_margin: 0.5}
  # Closed-loop study §7.9: with the faster reference model and sim.yaml's
  # controller.asmc_integral settings, max |h - h_ref| is 40.6 ft (Case II) and
  # 39.3 ft (Case I) nominal and <= 96 ft over the box (disturbance on or off);
  # k dt <= 0.45 (also over 1200 s).
  adaptive:
    q: 1.0        # adaptive gain
    delta: 1.0    # boundary layer
