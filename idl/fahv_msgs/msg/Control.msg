# Control u_k for step k, held by the plant over [t_k, t_k+1); published by
# controller_node on /fahv/control.
builtin_interfaces/Time stamp  # t_k as ROS time
uint64 step                    # k
float64 t                      # [s] t_k, simulated time
float64[2] u                   # Phi [-], delta_e [rad]
float64[2] s                   # s1 [-], s2 [-]
float64 rho_hat                # [-] adaptive gain estimate
uint8[16] controller           # [-] controller name, ASCII, NUL-padded
