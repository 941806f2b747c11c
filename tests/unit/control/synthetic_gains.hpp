// Synthetic but consistent gains for the controller tests: random A, B, M
// (drawn from `n` with `rng`, in that order), Am = A - B M, Bm = B G, P = I so
// S = B^T, a uniform state scale of 2.
#pragma once

#include <random>

#include "fahv/gains/gains.hpp"

namespace fahv::control::testing {

inline gains::Gains synthetic_gains(std::mt19937& rng, std::normal_distribution<double>& n) {
  using namespace fahv::model;
  gains::Gains g;
  g.x_trim = State::Zero();
  g.x_trim(kH) = 85000;
  g.x_trim(kV) = 7700;
  g.u_trim = Input(0.27, 0.21);
  for (int i = 0; i < 9; ++i)
    for (int j = 0; j < 9; ++j) g.A(i, j) = 0.1 * n(rng);
  for (int i = 0; i < 9; ++i)
    for (int j = 0; j < 2; ++j) g.B(i, j) = n(rng);
  for (int i = 0; i < 2; ++i)
    for (int j = 0; j < 9; ++j) g.M(i, j) = 0.2 * n(rng);
  g.G << 1.0, 0.1, -0.2, 0.5;
  g.Am = g.A - g.B * g.M;
  g.Bm = g.B * g.G;
  g.P = StateMatrix::Identity();
  g.S = g.B.transpose();
  g.SB_inv = (g.S * g.B).inverse();
  g.SB_inv_S_Am = g.SB_inv * g.S * g.Am;
  g.state_scale = State::Constant(2.0);
  g.S_norm = (g.S * g.state_scale.asDiagonal()).operatorNorm();
  g.q = 3.0;
  g.delta = 0.05;
  return g;
}

}  // namespace fahv::control::testing
