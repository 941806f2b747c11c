// The controller gains file: everything the reference and controller nodes need,
// produced by synthesis_tool (method.md §3-6). All vectors and matrices are in
// physical units (ft, ft/s, rad, ...) and in deviation coordinates about the trim
// (x <- x - x_trim, u <- u - u_trim), except `state_scale`, which defines the
// scaled coordinates x_bar = x ./ state_scale in which the norms of the bound
// ||psi|| <= r ||e|| and of the control law (Eq. 24) are taken.
#pragma once

#include <Eigen/Core>
#include <filesystem>
#include <map>
#include <optional>
#include <string>

#include "fahv/model/state.hpp"

namespace fahv::gains {

inline constexpr const char* kGainsSchema = "fahvsim.gains/1";
/// The last line of a gains file: the SHA-256 of every byte before it, so that
/// a hand edit or a truncation is refused by every reader.
inline constexpr const char* kContentDigestKey = "content_sha256";

using SurfaceMatrix = Eigen::Matrix<double, model::kNumInputs, model::kNumStates>;   // 2x9
using FeedbackMatrix = Eigen::Matrix<double, model::kNumInputs, model::kNumStates>;  // 2x9
using InputSquare = Eigen::Matrix<double, model::kNumInputs, model::kNumInputs>;     // 2x2

// The integral-augmented design of asmc_integral (method.md §4-6 on the
// augmented error model): e_a = [e; zeta], zeta = integral of [V, h] errors,
//   e_a_dot = Abar e_a + Bbar v + [psi; 0],  Abar = [Am 0; C 0],  Bbar = [B; 0],
// an LQR on (Abar, Bbar) gives K (Am_a = Abar - Bbar K, Hurwitz), Theorem 1 on
// (Am_a, Bbar) gives P and the surface s = S e_a. Deviation units as above;
// zeta in ft (V integral, ft/s * s) and ft*s (h integral).
inline constexpr int kNumIntegrals = 2;                                  ///< V, h
inline constexpr int kNumAugStates = model::kNumStates + kNumIntegrals;  // 11
using AugVector = Eigen::Matrix<double, kNumAugStates, 1>;
using AugMatrix = Eigen::Matrix<double, kNumAugStates, kNumAugStates>;
using AugInputMatrix = Eigen::Matrix<double, kNumAugStates, model::kNumInputs>;
using AugSurface = Eigen::Matrix<double, model::kNumInputs, kNumAugStates>;
using IntegralVector = Eigen::Matrix<double, kNumIntegrals, 1>;

struct IntegralGains {
  IntegralVector integral_scale = IntegralVector::Ones();  ///< of zeta: V ft, h ft*s
  AugSurface K = AugSurface::Zero();            ///< augmented LQR gain, Abar - Am_a = Bbar K
  AugMatrix Am = AugMatrix::Zero();             ///< Am_a = Abar - Bbar K, Hurwitz
  AugMatrix P = AugMatrix::Zero();              ///< P > 0 of Theorem 1, physical units
  double mu = 0.0;                              ///< 1/epsilon of the LMI
  double r = 0.0;                               ///< robustness bound used for P
  double r_margin = 0.0;                        ///< largest r found feasible, >= r
  AugSurface S = AugSurface::Zero();            ///< S = Bbar^T P^-1, s = S e_a
  InputSquare SB_inv = InputSquare::Zero();     ///< (S Bbar)^-1
  AugSurface SB_inv_S_Am = AugSurface::Zero();  ///< (S Bbar)^-1 S Am_a
  double S_norm = 0.0;                          ///< ||S diag(state_scale, integral_scale)||_2
  double q = 0.0;                               ///< adaptive gain
  double delta = 0.0;                           ///< boundary layer
};

struct Gains {
  // --- provenance ---------------------------------------------------------
  std::string schema = kGainsSchema;
  std::string created_utc;                    ///< ISO 8601
  std::map<std::string, std::string> inputs;  ///< e.g. vehicle_file, vehicle_sha256, design_sha256
  std::map<std::string, std::string> statuses;  ///< solver statuses, e.g. trim: "Solve_Succeeded"
  std::map<std::string, double> checks;         ///< every verification value, by name
  /// SHA-256 of the file's bytes before its content_sha256 line (set by
  /// read_gains; write_gains computes it).
  std::string content_sha256;

  // --- trim (method.md §3) ------------------------------------------------
  model::State x_trim = model::State::Zero();
  model::Input u_trim = model::Input::Zero();

  // --- scaling -------------------------------------------------------------
  model::State state_scale = model::State::Ones();  ///< Dx diagonal (x_bar = x ./ Dx)
  model::Input input_scale = model::Input::Ones();  ///< Du diagonal

  // --- linearization (Eq. 2) ----------------------------------------------
  model::StateMatrix A = model::StateMatrix::Zero();
  model::InputMatrix B = model::InputMatrix::Zero();
  model::OutputMatrix C = model::OutputMatrix::Zero();

  // --- reference model (Eq. 4, Assumption 3) ------------------------------
  FeedbackMatrix M = FeedbackMatrix::Zero();  ///< A - Am = B M
  InputSquare G = InputSquare::Zero();        ///< Bm = B G
  model::StateMatrix Am = model::StateMatrix::Zero();
  model::InputMatrix Bm = model::InputMatrix::Zero();

  // --- sliding surface and Theorem 1 (Eq. 9-16) ---------------------------
  model::StateMatrix P = model::StateMatrix::Zero();  ///< P > 0, physical units
  double mu = 0.0;                                    ///< 1/epsilon of the LMI
  double r = 0.0;                                     ///< robustness bound used for P
  double r_margin = 0.0;  ///< largest r found feasible (bisection, or r itself), >= r
  SurfaceMatrix S = SurfaceMatrix::Zero();            ///< S = B^T P^-1, s = S e
  InputSquare SB_inv = InputSquare::Zero();           ///< (S B)^-1
  SurfaceMatrix SB_inv_S_Am = SurfaceMatrix::Zero();  ///< (S B)^-1 S Am
  double S_norm = 0.0;  ///< ||S diag(state_scale)||_2, the scaled norm

  // --- adaptive law (Eq. 24-25) -------------------------------------------
  double q = 0.0;      ///< adaptive gain of d(rho_hat)/dt = q ||s|| ||S|| ||e||
  double delta = 0.0;  ///< boundary layer of s/(||s|| + delta)

  // --- asmc_integral (optional section `asmc_integral`) --------------------
  std::optional<IntegralGains> integral;
};

/// Writes atomically (temporary file in the same folder, then rename): a failed
/// write leaves any previous file untouched. Numbers at full precision (%.17g);
/// the last line is the content digest (kContentDigestKey).
void write_gains(const Gains& gains, const std::filesystem::path& file);

/// Reads and validates (schema, sizes, finiteness, then the content digest: a
/// file edited by hand or cut short is refused, then every relation of the
/// synthesis re-checked from the file's own matrices, gains_check.hpp: a file
/// edited and re-hashed is refused); errors name file and key.
Gains read_gains(const std::filesystem::path& file);

}  // namespace fahv::gains
