# Acceptance of asmc_integral (issue: controllers beyond the paper): 1000
# Monte Carlo draws of the +-10 % / +-5 % box plus the worst-case vertex search,
# Case II and Case I, disturbance (method.md §7) off and on, 300 s at 1 ms, ERK.
schema: fahvsim.campaign/1
name: ctrl_acceptance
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
  seed: 2026
worst_case:
  metric: max_abs_e_h_ft
  budget: 40
