// State, input and output vectors of the longitudinal FAHV model (Hu et al. 2012, Eq. 1).
//
//   index  symbol  unit     meaning
//   0      h       ft       altitude
//   1      V       ft/s     speed
//   2      alpha   rad      angle of attack
//   3      theta   rad      pitch angle
//   4      Q       rad/s    pitch rate
//   5      eta1    -        first generalized elastic coordinate
//   6      eta1d   1/s      its rate
//   7      eta2    -        second generalized elastic coordinate
//   8      eta2d   1/s      its rate
//
//   input  0 Phi (fuel-to-air ratio, -), 1 delta_e (elevator, rad)
//   output 0 V (ft/s), 1 h (ft);  flight-path angle gamma = theta - alpha.
#pragma once

#include <Eigen/Core>
#include <array>
#include <string_view>

namespace fahv::model {

inline constexpr int kNumStates = 9;
inline constexpr int kNumInputs = 2;
inline constexpr int kNumOutputs = 2;

enum StateIndex : int {
  kH = 0,
  kV = 1,
  kAlpha = 2,
  kTheta = 3,
  kQ = 4,
  kEta1 = 5,
  kEta1Dot = 6,
  kEta2 = 7,
  kEta2Dot = 8,
};

enum InputIndex : int { kPhi = 0, kDeltaE = 1 };
enum OutputIndex : int { kOutV = 0, kOutH = 1 };

template <typename T>
using StateT = Eigen::Matrix<T, kNumStates, 1>;
template <typename T>
using InputT = Eigen::Matrix<T, kNumInputs, 1>;

using State = StateT<double>;
using Input = InputT<double>;
using Output = Eigen::Matrix<double, kNumOutputs, 1>;
using StateMatrix = Eigen::Matrix<double, kNumStates, kNumStates>;
using InputMatrix = Eigen::Matrix<double, kNumStates, kNumInputs>;
using OutputMatrix = Eigen::Matrix<double, kNumOutputs, kNumStates>;

/// Names as used in configuration, recordings and reports.
inline constexpr std::array<std::string_view, kNumStates> kStateNames = {
    "h", "V", "alpha", "theta", "Q", "eta1", "eta1_dot", "eta2", "eta2_dot"};
inline constexpr std::array<std::string_view, kNumStates> kStateUnits = {
    "ft", "ft/s", "rad", "rad", "rad/s", "-", "1/s", "-", "1/s"};
/// Units of the state derivatives, for reports.
inline constexpr std::array<std::string_view, kNumStates> kStateRateUnits = {
    "ft/s", "ft/s^2", "rad/s", "rad/s", "rad/s^2", "1/s", "1/s^2", "1/s", "1/s^2"};
inline constexpr std::array<std::string_view, kNumInputs> kInputNames = {"Phi", "delta_e"};
inline constexpr std::array<std::string_view, kNumInputs> kInputUnits = {"-", "rad"};

/// y = C x = [V, h] (Eq. 2).
inline OutputMatrix output_matrix() {
  OutputMatrix C = OutputMatrix::Zero();
  C(kOutV, kV) = 1.0;
  C(kOutH, kH) = 1.0;
  return C;
}

inline Output output(const State& x) {
  return Output(x(kV), x(kH));
}

inline constexpr double kDegToRad = 0.017453292519943295;
inline constexpr double kRadToDeg = 57.29577951308232;

}  // namespace fahv::model
