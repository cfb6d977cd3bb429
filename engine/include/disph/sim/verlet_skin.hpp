// The Verlet skin of a neighbour-list build, chosen from how fast the particles used up the skin of the last one
// (docs/performance.md, "Memory per particle"). The lists hold every pair within (1 + skin) of the support, and a
// list lasts while h_i + d_max <= (1 + skin) h_i(build) for every particle (d_max the largest displacement since the
// build), so the skin costs list entries in proportion to (1 + skin)^D and a short-lived list costs rebuilds.
#pragma once

#include <algorithm>
#include <cstdint>

namespace disph {

struct VerletSkin {
    // The skin of the first build, and the least of any: 1.02³ holds 6 % more entries than the support in 3-D,
    // against 33 % at a skin of 0.1.
    static constexpr double min = 0.02;
    // A list is to last this many steps at the measured rate: one rebuild costs about 0.6 of a step at rest
    // (bench/README.md, list_s against wall_s), so rebuilds then add about 3 %.
    static constexpr double target_steps = 20.0;

    // used: max_i (h_i + d_max) / h_i(build) - 1 when the last list expired, after `steps` steps (>= 1);
    // max_skin: /numerics/neighbor_skin, the largest skin.
    static double next(double used, std::uint64_t steps, double max_skin) {
        const double rate = used / static_cast<double>(std::max<std::uint64_t>(steps, 1));
        return std::clamp(rate * target_steps, first(max_skin), max_skin);
    }
    static double first(double max_skin) { return std::min(min, max_skin); }
};

}  // namespace disph
