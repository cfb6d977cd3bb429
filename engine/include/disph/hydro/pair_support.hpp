// The geometry of a pair inside the symmetric support |x_ij| < 2 max(h_i, h_j) (Kernel::support_factor × the
// larger h). Pair sums that must be antisymmetric (forces, transport) take j when either kernel reaches it, so
// that i sees j exactly when j sees i.
#pragma once

#include "disph/core/box.hpp"

#include <algorithm>
#include <cmath>
#include <optional>

namespace disph::hydro {

template <int Dim>
struct PairGeometry {
    Vec<Dim> x;   // x_i − x_j, minimum image [m]
    double r2;    // |x_ij|² [m²]
    double r;     // |x_ij| [m]
};

// Always inlined: called out of line (GCC 12's choice at -O3) it cost the force pass 21 % of its throughput
// (bench/throughput.cpp, Wendland C2, 32³, one thread: 3.39e5 against 4.11e5 particle-steps/s).
// With SkipCoincident, a pair at zero distance counts as outside (sums that divide by |x_ij|).
template <class Kernel, bool SkipCoincident = false, int Dim>
[[gnu::always_inline]] inline std::optional<PairGeometry<Dim>> in_pair_support(const MinimumImage<Dim>& image,
                                                                               const Vec<Dim>& xi, const Vec<Dim>& xj,
                                                                               double hi, double hj) {
    const Vec<Dim> xij = image.separation(xi, xj);
    const double r2 = norm2(xij);
    const double H = Kernel::support_factor * std::max(hi, hj);
    if (r2 >= H * H || (SkipCoincident && r2 == 0.0)) return std::nullopt;
    return PairGeometry<Dim>{xij, r2, std::sqrt(r2)};
}

}  // namespace disph::hydro
