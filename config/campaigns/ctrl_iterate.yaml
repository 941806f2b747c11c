# Design iterations of asmc_integral (docs/closed_loop_study.md): 50 Monte Carlo
# draws of the +-10 % / +-5 % box and a short worst-case search, Case II and
# Case I, 300 s at 1 ms, ERK. Units: s, ft, ft/s; fractions for the box.
schema: fahvsim.campaign/1
name: ctrl_iterate
base_config: ../sim.yaml
cases: [case2, case1]
controllers: [asmc_integral]
horizon_s: 300.0
disturbance: [off]
integrator: erk
pass:
  max_abs_e_V_ft_s: 5.0      # ft/s, bound on max |V - V_ref|
  max_abs_e_h_ft: 100.0      # ft, bound on max |h - h_ref|
  validity: {Phi_min: 0.0, Phi_max: 1.0}
monte_carlo:
  draws: 50
  seed: 101
worst_case:
  metric: max_abs_e_h_ft
  budget: 20
