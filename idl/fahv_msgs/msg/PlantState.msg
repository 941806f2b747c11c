# Plant state x_k at simulated time t_k, published by plant_node on /fahv/plant/state.
# A trailing comment "# name [unit], ..." names each array element and its unit;
# fahv_bag export turns them into CSV column names.
builtin_interfaces/Time stamp  # t_k as ROS time
uint64 step                    # k
float64 t                      # [s] t_k, simulated time
float64[9] x                   # h [ft], V [ft/s], alpha [rad], theta [rad], Q [rad/s], eta1 [-], eta1_dot [1/s], eta2 [-], eta2_dot [1/s]
float64[2] y                   # V [ft/s], h [ft]
# u: the input held over [t_k-1, t_k) (the trim input at k = 0)
float64[2] u                   # Phi [-], delta_e [rad]
uint8 status                   # [-] 0 running, 1 horizon reached (last sample), 2 aborted
