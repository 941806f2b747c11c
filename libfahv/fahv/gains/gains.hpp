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
  double r_margin = 0.0;                              ///< largest feasible r (bisection)
  SurfaceMatrix S = SurfaceMatrix::Zero();            ///< S = B^T P^-1, s = S e
  InputSquare SB_inv = InputSquare::Zero();           ///< (S B)^-1
  SurfaceMatrix SB_inv_S_Am = SurfaceMatrix::Zero();  ///< (S B)^-1 S Am
  double S_norm = 0.0;  ///< ||S diag(state_scale)||_2, the scaled norm

  // --- adaptive law (Eq. 24-25) -------------------------------------------
  double q = 0.0;      ///< adaptive gain of d(rho_hat)/dt = q ||s|| ||S|| ||e||
  double delta = 0.0;  ///< boundary layer of s/(||s|| + delta)
};

/// Writes atomically (temporary file in the same folder, then rename): a failed
/// write leaves any previous file untouched. Numbers at full precision (%.17g);
/// the last line is the content digest (kContentDigestKey).
void write_gains(const Gains& gains, const std::filesystem::path& file);

/// Reads and validates (schema, sizes, finiteness, then the content digest: a
/// file edited by hand or cut short is refused); errors name file and key.
Gains read_gains(const std::filesystem::path& file);

}  // namespace fahv::gains
