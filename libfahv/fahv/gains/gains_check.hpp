// The gains file checked by its mathematics: every relation the synthesis
// established (method.md §4-6) re-verified from the file's own matrices. The
// content digest only says that the bytes are those that were hashed; these
// relations say that the numbers are gains the synthesis could have written: a
// file whose digest was recomputed after an edit of one digit of M, P, S, K, ...
// is refused.
//
// Each relation is measured in a form that does not depend on the units
// (componentwise relative residuals, or norms in the synthesis' scaled
// coordinates x_bar = x ./ state_scale), and its tolerance sits between what
// the synthesis' own output meets (round-off, ~1e-16) and what the change of
// one significant digit of an entry gives (~1e-2 .. 1e-1 of that entry).
#pragma once

#include <string>
#include <vector>

#include "fahv/gains/gains.hpp"

namespace fahv::gains {

struct Relation {
  std::string key;       ///< the key the relation defines, e.g. "Am", "asmc_integral.S"
  std::string relation;  ///< e.g. "A - Am = B M (Assumption 3, Eq. 4)"
  std::string measure;   ///< what `value` is, e.g. "componentwise relative residual"
  double value = 0.0;    ///< measured
  double bound = 0.0;    ///< the tolerance
  bool at_most = true;   ///< passes iff value <= bound (else iff value < bound)
  std::string where;     ///< the worst entry, e.g. "Am[1][4]" ("" if not an entry)
  bool passed() const { return at_most ? value <= bound : value < bound; }
};

/// Every relation of the core design and, if present, of asmc_integral, in
/// the order they are checked (cheap structural ones first).
std::vector<Relation> measure_relations(const Gains& gains);

/// Throws config::ConfigError naming `file`, the key, the relation, the value
/// measured and the tolerance for the first relation that fails.
void check_relations(const Gains& gains, const std::string& file);

}  // namespace fahv::gains
