# The comparison table of docs/closed_loop_study.md: baseline, asmc (the paper's
# law) and asmc_integral on the same 100 draws of the +-10 % / +-5 % box, Case II
# and Case I, disturbance off and on, 300 s at 1 ms, ERK. asmc with bounded
# adaptation: ctrl_compare_bounded.yaml (same draws, its own base configuration).
schema: fahvsim.campaign/1
name: ctrl_compare
base_config: ../sim.yaml
cases: [case2, case1]
controllers: [baseline, asmc, asmc_integral]
horizon_s: 300.0
disturbance: [off, on]
integrator: erk
pass:
  max_abs_e_V_ft_s: 5.0      # ft/s
  max_abs_e_h_ft: 100.0      # ft
  validity: {Phi_min: 0.0, Phi_max: 1.0}
monte_carlo:
  draws: 100
  seed: 2026
vertices:
  list:   # the worst corners of the ctrl_iterate worst-case search (Case II, Case I) and of
          # ctrl_acceptance's (the same corner in both cases, disturbance off)
    - {CL_alpha: 1, CL_delta_e: 1, CL_0: -1, CD_alpha2: -1, CD_alpha: 1, CD_delta_e2: 1, CD_delta_e: -1, CD_0: 1, CM_alpha2: -1, CM_alpha: -1, CM_0: 1, c_e: -1, S: 1, cbar: -1}
    - {CL_alpha: 1, CL_delta_e: -1, CL_0: -1, CD_alpha2: 1, CD_alpha: 1, CD_delta_e2: 1, CD_delta_e: 1, CD_0: -1, CM_alpha2: -1, CM_alpha: 1, CM_0: 1, c_e: 1, S: 1, cbar: -1}
    - {CL_alpha: -1, CL_delta_e: -1, CL_0: 1, CD_alpha2: -1, CD_alpha: 1, CD_delta_e2: -1, CD_delta_e: -1, CD_0: -1, CM_alpha2: -1, CM_alpha: -1, CM_0: -1, c_e: 1, S: -1, cbar: 1}
