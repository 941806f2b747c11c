# FAHV vehicle: the control-oriented curve-fit model used by Hu, Wu, Hu & Gao (2012).
# Every parameter has one key; its unit and provenance are in the comment.
# Units are US customary per unit span: ft, slug, s, lbf, rad.
# "CFM" = Parker, Serrani, Yurkovich, Bolender & Doman (2007), control-oriented model.
# See docs/method.md §1-2 for the derivations.
schema: fahvsim.vehicle/1

mass_properties:
  m: 300.0            # slug/ft. CFM; reproduces the paper's B(2,1) = 24.42
  Iyy: 5.0e5          # slug*ft^2/ft. Reproduces the paper's A(5,3) = 2.946

geometry:
  S: 17.0             # ft^2/ft, reference area. CFM
  cbar: 17.0          # ft, mean aerodynamic chord. CFM
  zT: 8.36            # ft, thrust moment arm. CFM

environment:
  g: 32.17            # ft/s^2, gravity
  rho0: 6.7429e-5     # slug/ft^3, density at h0. CFM
  h0: 85000.0         # ft, reference altitude of the exponential atmosphere. CFM
  hs: 21358.0         # ft, scale height (1/hs = 4.682e-5 1/ft). CFM; confirmed by the paper's A(2,1)

aerodynamics:
  CL_alpha: 4.6773        # 1/rad. CFM
  CL_delta_e: 0.76224     # 1/rad. CFM
  CL_0: -0.018714         # -. CFM
  CD_alpha2: 5.8224       # 1/rad^2. CFM
  CD_alpha: -0.045315     # 1/rad. CFM
  CD_delta_e2: 0.81993    # 1/rad^2. CFM
  CD_delta_e: 2.7699e-4   # 1/rad. CFM
  CD_0: 0.010131          # -. CFM
  CM_alpha2: 6.2926       # 1/rad^2. CFM
  CM_alpha: 2.1335        # 1/rad. CFM
  CM_0: 0.18979           # -. CFM
  c_e: -1.2897            # 1/rad, elevator moment coefficient. CFM

propulsion:
  # T = (beta1 Phi + beta2) alpha^3 + (beta3 Phi + beta4) alpha^2
  #   + (beta5 Phi + beta6) alpha + (beta7 Phi + beta8)        [lbf/ft]
  beta1: -3.7693e5    # lbf/ft/rad^3. CFM
  beta2: -3.7225e4    # lbf/ft/rad^3. CFM
  beta3: 2.6814e4     # lbf/ft/rad^2. CFM
  beta4: -1.7277e4    # lbf/ft/rad^2. CFM
  beta5: 3.5542e4     # lbf/ft/rad. CFM
  beta6: -2.4216e3    # lbf/ft/rad. CFM
  beta7: 6.3785e3     # lbf/ft. CFM
  beta8: -1.0090e2    # lbf/ft. CFM

elastic:
  # Reconstructed from the paper's printed A and B (Eq. 26-28), method.md §2:
  # the eta rows show bare -omega^2 and -2 zeta omega, i.e. a decoupled model.
  zeta1: 0.02         # -. From A(7,7) = -0.66 = -2 zeta1 omega1
  omega1: 16.5        # rad/s. From A(7,6) = -272.25 = -omega1^2
  zeta2: 0.02         # -. From A(9,9) = -0.8 = -2 zeta2 omega2
  omega2: 20.0        # rad/s. From A(9,8) = -400 = -omega2^2
  psi1: 0.0           # slug*ft/ft, inertial coupling. 0: decoupled, as the printed matrices imply
  psi2: 0.0           # slug*ft/ft, inertial coupling. 0: decoupled
  N1_alpha2: 0.0      # 1/(s^2 rad^2). Not visible in the printed matrices; 0
  N1_alpha: 4648.0    # 1/(s^2 rad). From A(7,3) = 4648
  N1_0: 288.771       # 1/s^2. Makes eta1 = N1/omega1^2 the paper's Table 1 deflection
  N2_alpha2: 0.0      # 1/(s^2 rad^2). Not visible in the printed matrices; 0
  N2_alpha: 2598.0    # 1/(s^2 rad). From A(9,3) = 2598
  N2_delta_e: -1247.0 # 1/(s^2 rad). |B(9,2)| = 1247, the only value with Bm = B G; sign lost in the text
  N2_0: 666.545       # 1/s^2. Makes eta2 = N2/omega2^2 the paper's Table 1 deflection
