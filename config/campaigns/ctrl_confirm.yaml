# Confirmation of asmc_integral on a Monte Carlo seed never used while tuning:
# 1000 draws of the +-10 % / +-5 % box, Case II and Case I, disturbance
# (method.md §7) off and on, 300 s at 1 ms, ERK. (ctrl_acceptance.yaml is the
# tuned-on seed's campaign; the closed-loop study §7.9 gives both.)
schema: fahvsim.campaign/1
name: ctrl_confirm
base_config: ../sim.yaml
cases: [case2, case1]
controllers: [asmc_integral]
horizon_s: 300.0
disturbance: [off, on]
integrator: erk
pass:
  max_abs_e_V_ft_s: 5.0      # ft/s
  max_abs_e_h_ft: 100.0      # ft
  validity: {Phi_min: 0.0, Phi_max: 1.0}
monte_carlo:
  draws: 1000
  seed: 40961
