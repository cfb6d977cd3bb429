#include "disph/neighbors/neighbor_list.hpp"

#include "disph/parallel/loops.hpp"

#include <algorithm>
#include <array>
#include <cstdint>
#include <cmath>
#include <limits>
#include <stdexcept>

#ifdef _OPENMP
#include <omp.h>
#endif

namespace disph {

namespace {

int max_threads() {
#ifdef _OPENMP
    return omp_get_max_threads();
#else
    return 1;
#endif
}

int thread_id() {
#ifdef _OPENMP
    return omp_get_thread_num();
#else
    return 0;
#endif
}

// LSD radix sort of indices below 2^bits, in passes of at most 8 bits. Candidates arrive in no
// predictable order, so std::sort mispredicts about every other comparison; this has no data-
// dependent branch and on disordered positions makes a rebuild several times faster.
class RadixSort {
  public:
    explicit RadixSort(std::size_t n_values) {
        int bits = 1;
        while (bits < 31 && (std::size_t{1} << bits) < n_values) ++bits;
        passes_ = (bits + 7) / 8;
        digit_ = (bits + passes_ - 1) / passes_;
    }

    // Sorts a[0, n) using tmp[0, n); returns a or tmp, whichever holds the result.
    Index* operator()(Index* a, Index* tmp, std::size_t n) const {
        const std::uint32_t mask = (std::uint32_t{1} << digit_) - 1;
        for (int pass = 0; pass < passes_; ++pass) {
            const int shift = pass * digit_;
            std::array<std::uint32_t, 256> start{};
            for (std::size_t k = 0; k < n; ++k) ++start[(static_cast<std::uint32_t>(a[k]) >> shift) & mask];
            std::uint32_t sum = 0;
            for (std::uint32_t d = 0; d <= mask; ++d) {
                const std::uint32_t c = start[d];
                start[d] = sum;
                sum += c;
            }
            for (std::size_t k = 0; k < n; ++k) tmp[start[(static_cast<std::uint32_t>(a[k]) >> shift) & mask]++] = a[k];
            std::swap(a, tmp);
        }
        return a;
    }

  private:
    int passes_ = 1;
    int digit_ = 1;
};

// Gives v room for n elements without the geometric growth of resize, which could double the capacity of a
// list that grew by one pair; the old storage is released first, so it is never held twice.
void reserve_exactly(std::vector<Index>& v, std::size_t n) {
    if (n <= v.capacity()) return;
    std::vector<Index>().swap(v);
    v.reserve(n);
}

}  // namespace

template <int Dim>
void CellList<Dim>::build(const Box<Dim>& box, const std::vector<Vec<Dim>>& x, std::size_t begin, std::size_t end,
                          double cell_size) {
    if (begin > end || end > x.size()) throw std::out_of_range("CellList::build: point range outside x");
    if (end > static_cast<std::size_t>(std::numeric_limits<Index>::max()))
        throw std::length_error("CellList::build: more points than Index can address");
    const std::size_t np = end - begin;
    box_ = box;

    std::array<double, Dim> extent{};
    for (int k = 0; k < Dim; ++k) {
        if (box.periodic[k]) {
            if (!(box.length(k) > 0.0)) throw std::invalid_argument("CellList::build: periodic axis of zero length");
            origin_[k] = box.lo[k];
            extent[k] = box.length(k);
            continue;
        }
        double lo = np ? x[begin][k] : 0.0;
        double hi = lo;
#pragma omp parallel for reduction(min : lo) reduction(max : hi) schedule(dynamic, parallel::light_chunk) if (parallel::split_light(np))
        for (std::size_t i = begin; i < end; ++i) {
            lo = std::min(lo, x[i][k]);
            hi = std::max(hi, x[i][k]);
        }
        origin_[k] = lo;
        extent[k] = hi - lo;
    }

    // The margin keeps every cell strictly wider than cell_size / reach, so rounding in the binning
    // cannot put two points closer than cell_size more than reach cells apart. A sparse set (cells
    // far outnumbering points) gets wider cells, which stays correct and bounds the memory.
    double w = cell_size * (1.0 + 1e-10) / reach;
    if (!(w > 0.0) || !std::isfinite(w)) w = std::max(1.0, *std::max_element(extent.begin(), extent.end()));
    const double max_cells = 2.0 * static_cast<double>(np) + 64.0;
    std::array<double, Dim> n{};
    for (;;) {
        double total = 1.0;
        for (int k = 0; k < Dim; ++k) {
            n[k] = box.periodic[k] ? std::max(1.0, std::floor(extent[k] / w)) : std::floor(extent[k] / w) + 1.0;
            total *= n[k];
        }
        if (total <= max_cells) break;
        w *= std::max(1.001, std::pow(total / max_cells, 1.0 / Dim));
    }
    std::size_t n_cells = 1;
    any_min_image_ = false;
    for (int k = 0; k < Dim; ++k) {
        n_[k] = static_cast<int>(n[k]);
        n_cells *= static_cast<std::size_t>(n_[k]);
        if (box.periodic[k]) {
            width_[k] = extent[k] / n[k];
            inv_width_[k] = n[k] / extent[k];
        } else {
            width_[k] = w;
            inv_width_[k] = 1.0 / w;
        }
        min_image_[k] = box.periodic[k] && n_[k] < 2 * reach + 1;
        any_min_image_ = any_min_image_ || min_image_[k];
    }

    cell_of_.resize(np);
#pragma omp parallel for schedule(dynamic, parallel::light_chunk) if (parallel::split_light(np))
    for (std::size_t i = 0; i < np; ++i) {
        Vec<Dim> q = x[begin + i];
        box.wrap(q);
        std::size_t id = 0;
        for (int k = Dim - 1; k >= 0; --k) {
            const double t = std::floor((q[k] - origin_[k]) * inv_width_[k]);
            const int c = static_cast<int>(std::clamp(t, 0.0, static_cast<double>(n_[k] - 1)));
            id = id * static_cast<std::size_t>(n_[k]) + static_cast<std::size_t>(c);
        }
        cell_of_[i] = static_cast<Index>(id);
    }

    // Stable counting sort: slots of a cell hold its points in ascending index order.
    cell_start_.assign(n_cells + 1, 0);
    for (std::size_t i = 0; i < np; ++i) ++cell_start_[cell_of_[i] + 1];
    for (std::size_t c = 0; c < n_cells; ++c) cell_start_[c + 1] += cell_start_[c];
    order_.resize(np);
    for (std::size_t i = 0; i < np; ++i) {
        Index& next = cell_start_[cell_of_[i]];  // advances to the cell's end, shifted back below
        order_[next++] = static_cast<Index>(begin + i);
    }
    for (std::size_t c = n_cells; c > 0; --c) cell_start_[c] = cell_start_[c - 1];
    cell_start_[0] = 0;
    Index max_pop = 0;
    for (std::size_t c = 0; c < n_cells; ++c) max_pop = std::max(max_pop, cell_start_[c + 1] - cell_start_[c]);
    std::size_t visited = 1;
    for (int k = 0; k < Dim; ++k) visited *= static_cast<std::size_t>(std::min(n_[k], 2 * reach + 1));
    max_candidates_ = std::min(np, visited * static_cast<std::size_t>(max_pop));

    xs_.resize(np);
#pragma omp parallel for schedule(dynamic, parallel::light_chunk) if (parallel::split_light(np))
    for (std::size_t s = 0; s < np; ++s) {
        Vec<Dim> q = x[order_[s]];
        box.wrap(q);
        xs_[s] = q;
    }
}

template <int Dim>
void NeighborList<Dim>::build(const Box<Dim>& box, const std::vector<Vec<Dim>>& x, const std::vector<double>& h,
                              std::size_t n_query, double scale) {
    if (h.size() != x.size()) throw std::invalid_argument("NeighborList::build: h and x differ in size");
    if (n_query > x.size()) throw std::invalid_argument("NeighborList::build: n_query exceeds the number of points");
    if (!(scale > 0.0)) throw std::invalid_argument("NeighborList::build: scale must be positive");
    const std::size_t np = x.size();

    double max_h = 0.0;
#pragma omp parallel for reduction(max : max_h) schedule(dynamic, parallel::light_chunk) if (parallel::split_light(np))
    for (std::size_t i = 0; i < np; ++i) max_h = std::max(max_h, h[i]);
    cells_.build(box, x, 0, np, scale * max_h);

    // |x_i - x_j| < scale max(h_i, h_j)  <=>  r^2 < max((scale h_i)^2, (scale h_j)^2), bitwise.
    const std::span<const Index> order = cells_.points_in_cell_order();
    cut2_.resize(np);
#pragma omp parallel for schedule(dynamic, parallel::light_chunk) if (parallel::split_light(np))
    for (std::size_t s = 0; s < np; ++s) {
        const double c = scale * h[order[s]];
        cut2_[s] = c * c;
    }

    // Two passes over the same candidates: the first counts every list, the second writes it sorted straight
    // into its place in the CSR arrays, so no second copy of the lists is ever held. Both passes make the same
    // comparisons, and the result does not depend on the schedule.
    constexpr std::size_t block = 256;
    const std::size_t n_blocks = (n_query + block - 1) / block;
    thread_scratch_.resize(static_cast<std::size_t>(max_threads()));
    const RadixSort sort(np);
    offsets_.assign(n_query + 1, 0);

#pragma omp parallel if (parallel::split_heavy(n_query))
    {
        std::vector<Index>& scratch = thread_scratch_[static_cast<std::size_t>(thread_id())];
        if (scratch.size() < 2 * cells_.max_candidates()) scratch.resize(2 * cells_.max_candidates());
        Index* const cand = scratch.data();
        Index* const sort_tmp = cand + cells_.max_candidates();
        // Writes to cand every point j (i itself included) with |x_i - x_j| < scale max(h_i, h_j); returns how many.
        // Branch-free append: about one candidate in four is a neighbour, in no predictable pattern.
        const auto gather = [&](std::size_t i) {
            const double c_i = scale * h[i];
            const double cut2_i = c_i * c_i;
            std::size_t found = 0;
            cells_.for_each_candidate(x[i], [&, cut2_i](std::size_t s, double r2) {
                cand[found] = order[s];
                found += static_cast<std::size_t>(r2 < std::max(cut2_i, cut2_[s]));
            });
            return found;
        };
#pragma omp for schedule(dynamic, 1)
        for (std::size_t b = 0; b < n_blocks; ++b) {
            for (std::size_t i = b * block; i < std::min(n_query, (b + 1) * block); ++i) {
                const std::size_t found = gather(i);
                const bool self = std::find(cand, cand + found, static_cast<Index>(i)) != cand + found;
                offsets_[i + 1] = found - static_cast<std::size_t>(self);
            }
        }
#pragma omp single
        {
            max_neighbors_ = 0;
            for (std::size_t i = 0; i < n_query; ++i) {
                max_neighbors_ = std::max(max_neighbors_, offsets_[i + 1]);
                offsets_[i + 1] += offsets_[i];
            }
            reserve_exactly(indices_, offsets_[n_query]);
            indices_.resize(offsets_[n_query]);
        }
#pragma omp for schedule(dynamic, 1)
        for (std::size_t b = 0; b < n_blocks; ++b) {
            for (std::size_t i = b * block; i < std::min(n_query, (b + 1) * block); ++i) {
                const std::size_t found = gather(i);
                // The particle itself (r2 = 0) is taken out once, after sorting, not tested per candidate.
                Index* const sorted = sort(cand, sort_tmp, found);
                Index* const end = sorted + found;
                Index* const me = std::lower_bound(sorted, end, static_cast<Index>(i));
                Index* const out = std::copy(sorted, me, indices_.data() + offsets_[i]);
                std::copy(me != end && *me == static_cast<Index>(i) ? me + 1 : me, end, out);
            }
        }
    }
}

template class CellList<2>;
template class CellList<3>;
template class NeighborList<2>;
template class NeighborList<3>;

}  // namespace disph
