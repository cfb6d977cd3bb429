// When a particle loop is worth a thread team, and sums whose last bits do not depend on whether it ran.
#pragma once

#include "disph/parallel/team_governor.hpp"

#include <algorithm>
#include <concepts>
#include <utility>
#include <vector>

#ifdef _OPENMP
#include <omp.h>
#endif

namespace disph::parallel {

// Loops over fewer particles than these run on the calling thread alone (an `if` clause): below them,
// waking the team and meeting at the barrier costs more than the threads save, and beside another busy
// process far more (docs/performance.md, "Threads on a shared machine").
inline constexpr long heavy_loop_min = 8192;    // neighbour sums, equation-of-state calls
inline constexpr long light_loop_min = 32768;   // a few operations per particle

// Chunks of their dynamic schedules: when one thread loses its core to another process, the others
// take over the rest of the loop instead of waiting for it at the barrier.
inline constexpr int heavy_chunk = 256;
inline constexpr int light_chunk = 2048;

// Whether a loop over n particles runs on the team: long enough, and the team gets the CPUs for it.
template <std::integral I>
bool split_heavy(I n) {
    return std::cmp_greater_equal(n, heavy_loop_min) && team_gets_cpu();
}

template <std::integral I>
bool split_light(I n) {
    return std::cmp_greater_equal(n, light_loop_min) && team_gets_cpu();
}

inline int team_size() {
#ifdef _OPENMP
    return omp_get_max_threads();
#else
    return 1;
#endif
}

// Σ over i in [0, n) of term(i, acc) as `parallel for reduction(+ : …) schedule(static)` forms it on a
// team of team_size(): one partial per static block (the first n % team blocks one longer), each
// from Acc{}, added to Acc{} in block order (for two blocks the same as either order). The bits depend
// on the team size only, also when `split` is false and the blocks run one after the other.
template <class Acc, std::integral I, class Term>
Acc block_sum(I n, [[maybe_unused]] bool split, Term&& term) {  // split: read by the OpenMP pragma only
    const int team = team_size();
    std::vector<Acc> partial(static_cast<std::size_t>(team));
#pragma omp parallel for schedule(dynamic, 1) if (split)
    for (int b = 0; b < team; ++b) {
        const I q = n / team, r = n % team;
        const I begin = b * q + std::min<I>(b, r), end = begin + q + (b < r ? 1 : 0);
        Acc acc{};
        for (I i = begin; i < end; ++i) term(i, acc);
        partial[static_cast<std::size_t>(b)] = acc;
    }
    Acc total{};
    for (const Acc& p : partial) total += p;
    return total;
}

}  // namespace disph::parallel
