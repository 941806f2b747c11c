# A small campaign for the tests: 8 flights of 5 s (6 Monte Carlo draws, 2
# vertices), Case II, ASMC. Units: s, ft, ft/s; fractions for the box.
schema: fahvsim.campaign/1
name: smoke
base_config: ../sim.yaml     # relative to this file
cases: [case2]               # case1 | case2 (method.md §7)
controllers: [asmc]          # registered controllers
horizon_s: 5.0               # s of simulated time per flight
disturbance: [off]           # off | on: plant.disturbance of the base configuration
integrator: erk              # cvode | erk: overrides plant.integrator
pass:
  max_abs_e_V_ft_s: 5.0      # ft/s, bound on max |V - V_ref|
  max_abs_e_h_ft: 200.0      # ft, bound on max |h - h_ref|
  validity: {Phi_min: 0.0, Phi_max: 1.0}   # - , the model's range of the fuel-to-air ratio
monte_carlo:
  draws: 6
  seed: 7
vertices:
  list:
    - {S: 1, c_e: -1, CL_alpha: 1}
    - {S: -1, c_e: 1, CL_alpha: -1}
