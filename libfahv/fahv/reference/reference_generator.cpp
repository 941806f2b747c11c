#include "fahv/reference/reference_generator.hpp"

#include <Eigen/Eigenvalues>
#include <cmath>
#include <stdexcept>
#include <string>

#include "fahv/model/column_product.hpp"

namespace fahv::reference {

using model::kH;
using model::kV;

ReferenceGenerator::ReferenceGenerator(const ReferenceModel& model,
                                       const ReferenceSettings& settings,
                                       const model::VehicleParams& atmosphere,
                                       double control_period_s)
    : model_(model), settings_(settings), atmosphere_(atmosphere), dt_(control_period_s) {
  if (!(dt_ > 0.0)) throw std::invalid_argument("ReferenceGenerator: control period must be > 0");
  if (settings_.which == Case::kCase1) {
    command_dev_ = Vector2(0.0, settings_.case1_climb_ft);
  } else {
    command_dev_ = Vector2(settings_.case2_step_V_ft_s, settings_.case2_step_h_ft);
  }
  substeps_ = settings_.substeps;
  if (substeps_ == 0) {
    // RK4 is accurate and stable for |lambda| h <= 0.5 with a wide margin.
    const double wn = settings_.prefilter_omega_n_rad_s;
    double fastest = wn * (settings_.prefilter_zeta + 1.0);
    const auto eig = model_.Am.eigenvalues();
    for (Eigen::Index i = 0; i < eig.size(); ++i) fastest = std::max(fastest, std::abs(eig(i)));
    substeps_ = std::max(1, static_cast<int>(std::ceil(fastest * dt_ / 0.5)));
  }
  if (settings_.which == Case::kCase2) make_linear_step(dt_ / substeps_);
  fill_sample();
}

void ReferenceGenerator::make_linear_step(double h) {
  const double wn = settings_.prefilter_omega_n_rad_s;
  const double zeta = settings_.prefilter_zeta;
  // z' = Az z + bz: the rows of derivative() for Case II, r = [z(2), z(0)].
  ZMatrix Az = ZMatrix::Zero();
  Z bz = Z::Zero();
  Az(0, 1) = 1.0;
  Az(1, 0) = -wn * wn;
  Az(1, 1) = -2.0 * zeta * wn;
  bz(1) = wn * wn * command_dev_(1);
  Az(2, 3) = 1.0;
  Az(3, 2) = -wn * wn;
  Az(3, 3) = -2.0 * zeta * wn;
  bz(3) = wn * wn * command_dev_(0);
  Az.bottomRightCorner<model::kNumStates, model::kNumStates>() = model_.Am;  // Eq. 4
  Az.block<model::kNumStates, 1>(4, 2) = model_.Bm.col(0);                   // dV_ref
  Az.block<model::kNumStates, 1>(4, 0) = model_.Bm.col(1);                   // dh_ref
  // A posteriori: Az z + bz is derivative(z) at the origin and on each axis.
  for (int j = -1; j < kZ; ++j) {
    Z z = Z::Zero();
    if (j >= 0) z(j) = 1.0;
    const Z want = derivative(z);
    const double err = (Az * z + bz - want).norm();
    if (!(err <= 1e-12 * (1.0 + want.norm()))) {
      throw std::logic_error(
          "ReferenceGenerator: the Case II linear form differs from the "
          "reference dynamics by " +
          std::to_string(err));
    }
  }
  const ZMatrix hA = h * Az;
  const ZMatrix hA2 = hA * hA;
  const ZMatrix hA3 = hA2 * hA;
  const ZMatrix I = ZMatrix::Identity();
  step_P_ = I + hA + hA2 / 2.0 + hA3 / 6.0 + hA3 * hA / 24.0;
  step_q_ = h * ((I + hA / 2.0 + hA2 / 6.0 + hA3 / 24.0) * bz);
  linear_ = true;
}

Vector2 ReferenceGenerator::r_deviation(const Z& z) const {
  const double dh = z(0);
  if (settings_.which == Case::kCase1) {
    // Constant dynamic pressure: V_ref = sqrt(2 q_bar / rho(h_ref)).
    const double h_ref = model_.x_trim(kH) + dh;
    const double rho = atmosphere_.rho0 * std::exp(-(h_ref - atmosphere_.h0) / atmosphere_.hs);
    const double V_ref = std::sqrt(2.0 * settings_.case1_qbar_psf / rho);
    return Vector2(V_ref - model_.x_trim(kV), dh);
  }
  return Vector2(z(2), dh);
}

ReferenceGenerator::Z ReferenceGenerator::derivative(const Z& z) const {
  const double wn = settings_.prefilter_omega_n_rad_s;
  const double zeta = settings_.prefilter_zeta;
  Z d;
  // Prefilter: y'' = wn^2 (c - y) - 2 zeta wn y'   (h channel, then V channel).
  d(0) = z(1);
  d(1) = wn * wn * (command_dev_(1) - z(0)) - 2.0 * zeta * wn * z(1);
  d(2) = z(3);
  d(3) = wn * wn * (command_dev_(0) - z(2)) - 2.0 * zeta * wn * z(3);
  // Reference model, Eq. 4.
  d.tail<model::kNumStates>() = model::column_product(model_.Am, z.tail<model::kNumStates>()) +
                                model::column_product(model_.Bm, r_deviation(z));
  return d;
}

void ReferenceGenerator::rk4_substep(double h) {
  const Z k1 = derivative(z_);
  const Z k2 = derivative(z_ + 0.5 * h * k1);
  const Z k3 = derivative(z_ + 0.5 * h * k2);
  const Z k4 = derivative(z_ + h * k3);
  z_ += (h / 6.0) * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
}

void ReferenceGenerator::advance() {
  const double h = dt_ / substeps_;
  for (int i = 0; i < substeps_; ++i) {
    if (linear_) {
      z_ = model::column_product(step_P_, z_) + step_q_;  // RK4 on z' = Az z + bz
    } else {
      rk4_substep(h);
    }
  }
  ++step_;
  fill_sample();
}

void ReferenceGenerator::fill_sample() {
  sample_.step = step_;
  sample_.t = static_cast<double>(step_) * dt_;
  const Vector2 y_trim(model_.x_trim(kV), model_.x_trim(kH));
  sample_.r = y_trim + r_deviation(z_);
  sample_.xm = model_.x_trim + z_.tail<model::kNumStates>();
  if (settings_.which == Case::kCase1) {
    const double h_cmd = model_.x_trim(kH) + command_dev_(1);
    const double rho = atmosphere_.rho0 * std::exp(-(h_cmd - atmosphere_.h0) / atmosphere_.hs);
    sample_.command = Vector2(std::sqrt(2.0 * settings_.case1_qbar_psf / rho), h_cmd);
  } else {
    sample_.command = y_trim + command_dev_;
  }
}

}  // namespace fahv::reference
