# The robustness study of docs/robustness.md: the shipped asmc and the baseline
# over the method.md §7 box (aerodynamic coefficients +-10 %, S and cbar +-5 %),
# Case I and Case II, with and without the §7 disturbance, 300 s at 1 ms.
# Per group: 100 Monte Carlo draws, then a worst-case search of max |h - h_ref|.
# Units: s, ft, ft/s. About 930 flights: ~3 min with --jobs 2 on 2 idle cores.
schema: fahvsim.campaign/1
name: robustness
base_config: ../sim.yaml     # relative to this file
cases: [case1, case2]
controllers: [asmc, baseline]
horizon_s: 300.0             # s (method.md §7)
disturbance: [off, on]
integrator: erk              # fixed-step RK4 (README "Integrators")
pass:
  max_abs_e_V_ft_s: 5.0      # ft/s
  max_abs_e_h_ft: 200.0      # ft
  validity: {Phi_min: 0.0, Phi_max: 1.0}
monte_carlo:
  draws: 100
  seed: 20261216
worst_case:
  metric: max_abs_e_h_ft
  budget: 16                 # flights per group for the search
