// Certified real roots of a polynomial with double coefficients, the truth behind the "reference"
// solver (arbitration in `zeroset compare`, the solver bench, the hard-case tests).
//
// The coefficients are taken as exact dyadic rationals. The answer is every double d in
// [tMin, tMax] to which some real root of that exact polynomial rounds (round to nearest, ties to
// even): distinct roots once each, a multiple root once, roots closer than an ulp that round to the
// same double once, ascending. A root half an ulp outside an end that rounds to the end counts.
// Every sign behind the answer is proven (exact integer arithmetic, or a floating-point evaluation
// whose rigorous error bound is below the value), or the solve gives up.
#pragma once

#include <span>
#include <vector>

namespace zs {

enum class CertifiedStatus {
    kOk,      // `roots` is the exact answer (possibly empty)
    kGaveUp,  // a resource cap was hit (degree > kMaxDegree, or exact numbers grew too large):
              // `roots` is empty and means nothing
};

// Roots as above, into `roots` (cleared first). NaN or infinite coefficients, an identically zero
// polynomial, a non-zero constant or an empty interval give kOk with no roots; infinite ends are
// clipped to a root bound.
CertifiedStatus CertifiedRoots(std::span<const double> coef, double tMin, double tMax,
                               std::vector<double> &roots);

}  // namespace zs
