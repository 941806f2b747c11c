# Reference for step k, published by reference_node on /fahv/reference.
# Absolute values (not deviations from trim).
builtin_interfaces/Time stamp  # t_k as ROS time
uint64 step                    # k
float64 t                      # [s] t_k, simulated time
float64[2] r                   # V_ref [ft/s], h_ref [ft]
float64[9] xm                  # h [ft], V [ft/s], alpha [rad], theta [rad], Q [rad/s], eta1 [-], eta1_dot [1/s], eta2 [-], eta2_dot [1/s]
float64[2] command             # V_cmd [ft/s], h_cmd [ft]
