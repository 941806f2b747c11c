# The reduced acceptance campaign flown on the loaded shared machine (30 draws;
# ctrl_acceptance.yaml is the full 1000-draw one) plus the worst-case vertex search,
# Case II and Case I, disturbance (method.md §7) off and on, 300 s at 1 ms, ERK.
schema: fahvsim.campaign/1
name: ctrl_acceptance_small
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
  draws: 30
  seed: 2026
worst_case:
  metric: max_abs_e_h_ft
  budget: 8
