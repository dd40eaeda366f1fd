#pragma once
// The 0.95 quantile of the chi-square distribution with N degrees of freedom (N = 1..9), DeepSORT's
// chi2inv95 table: the Mahalanobis gate for N-dimensional measurements.
#include "common/error.h"

namespace ldt::tracker {

/// chi2inv95[dof] for dof in 1..9 (dof 4: full (x, y, a, h) gate, dof 2: position only).
inline double ChiSquare95(int dof) {
  static constexpr double kTable[10] = {0.0,    3.8415, 5.9915, 7.8147, 9.4877,
                                        11.070, 12.592, 14.067, 15.507, 16.919};
  LDT_CHECK(dof >= 1 && dof <= 9, "chi-square table holds 1..9 degrees of freedom, got " << dof);
  return kTable[dof];
}

}  // namespace ldt::tracker
