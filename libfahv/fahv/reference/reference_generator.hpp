// Reference generation (method.md §4, §7): the command prefilter
//   H(s) = wn^2 / (s^2 + 2 zeta wn s + wn^2)       (one per commanded output)
// whose outputs form r = [dV_ref, dh_ref] (deviations from trim), and the
// reference model (Eq. 4)
//   xm_dot = Am xm + Bm r,   xm(0) = 0.
// Case I: h_ref = h* + prefiltered climb, V_ref = sqrt(2 q_bar exp((h_ref - h0)/hs) / rho0).
// Case II: V_ref = V* + prefiltered dV step, h_ref = h* + prefiltered dh step.
// Prefilter and reference model are integrated together with classical RK4 on a
// fixed grid (sub-steps of the control period), so every run is reproducible.
// In Case II the whole system is linear with a constant input, z' = Az z + bz,
// and one RK4 sub-step is exactly z+ = P z + q with P = I + hAz + (hAz)^2/2 +
// (hAz)^3/6 + (hAz)^4/24 and q = h (I + hAz/2 + (hAz)^2/6 + (hAz)^3/24) bz:
// the same method, one 13x13 product a sub-step instead of four evaluations.
#pragma once

#include <cstdint>

#include "fahv/model/state.hpp"
#include "fahv/model/vehicle_params.hpp"
#include "fahv/reference/reference_settings.hpp"

namespace fahv::reference {

using Vector2 = Eigen::Matrix<double, 2, 1>;

/// One reference sample, in absolute units (trim added back).
struct ReferenceSample {
  std::uint64_t step = 0;
  double t = 0.0;   ///< s
  Vector2 r;        ///< V_ref ft/s, h_ref ft (prefilter outputs)
  model::State xm;  ///< reference-model state, absolute
  Vector2 command;  ///< raw commands before the prefilter: V_cmd ft/s, h_cmd ft
};

struct ReferenceModel {
  model::State x_trim;
  model::Input u_trim;
  model::StateMatrix Am;
  model::InputMatrix Bm;
};

class ReferenceGenerator {
 public:
  ReferenceGenerator(const ReferenceModel& model, const ReferenceSettings& settings,
                     const model::VehicleParams& atmosphere, double control_period_s);

  /// The sample of the current step.
  const ReferenceSample& sample() const { return sample_; }
  /// Moves to the next step (t += control period).
  void advance();
  int substeps() const { return substeps_; }

 private:
  static constexpr int kZ = 4 + model::kNumStates;
  using Z = Eigen::Matrix<double, kZ, 1>;  // [h_f, h_f', V_f, V_f', xm]
  using ZMatrix = Eigen::Matrix<double, kZ, kZ>;
  Vector2 r_deviation(const Z& z) const;
  Z derivative(const Z& z) const;
  void rk4_substep(double h);
  // Case II: P and q of one sub-step (see the top of the file), checked
  // against derivative() when made.
  void make_linear_step(double h);
  void fill_sample();

  ReferenceModel model_;
  ReferenceSettings settings_;
  model::VehicleParams atmosphere_;
  double dt_;
  int substeps_;
  Vector2 command_dev_;  // [dV_cmd, dh_cmd]
  Z z_ = Z::Zero();
  bool linear_ = false;  // Case II: z+ = P z + q
  ZMatrix step_P_ = ZMatrix::Identity();
  Z step_q_ = Z::Zero();
  std::uint64_t step_ = 0;
  ReferenceSample sample_;
};

}  // namespace fahv::reference
