// Neighbour search: a periodic-aware cell list and, built from it, sorted CSR neighbour lists in O(N).
#pragma once

#include "disph/core/box.hpp"
#include "disph/core/memory.hpp"
#include "disph/core/particles.hpp"
#include "disph/core/vec.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <span>
#include <vector>

namespace disph {

// Uniform grid of cells over a set of points; periodic axes wrap, other axes span the points' extent.
//
// Cells are at least cell_size / reach wide and a query visits the reach cells on either side of
// its own along each axis: with reach = 2 that scans a third fewer candidates than reach = 1.
// Points are binned by a stable counting sort, so within a cell they keep ascending index order.
// Along a periodic axis with at least 2 reach + 1 cells a cell across the boundary is visited
// with a fixed image shift of ±L; with fewer every cell is visited once and the
// minimum image is taken per pair. Distances are then bitwise those of Box::separation for positions
// in [lo, hi) on periodic axes (as Box::wrap leaves them); points outside are wrapped for binning and
// agree to rounding only.
template <int Dim>
class CellList {
  public:
    static constexpr int reach = 2;

    // Bins points x[begin, end) into cells of at least cell_size / reach.
    void build(const Box<Dim>& box, const std::vector<Vec<Dim>>& x, std::size_t begin, std::size_t end, double cell_size);

    // Calls f(j) for every binned point j with |p - x_j| < radius (periodic minimum image), radius <= cell_size.
    template <class F>
    void for_each_within(const Vec<Dim>& p, double radius, F&& f) const {
        const double r2_max = radius * radius;
        for_each_candidate(p, [&](std::size_t slot, double r2) {
            if (r2 < r2_max) f(order_[slot]);
        });
    }

    // Calls f(slot, r2) for every binned point within reach cells of p's cell: slot is the point's
    // position in cell order (its index is point(slot)), r2 its squared minimum-image distance to p.
    template <class F>
    void for_each_candidate(const Vec<Dim>& p, F&& f) const;

    // Upper bound on the number of candidates one query visits (sizes a scratch buffer once).
    std::size_t max_candidates() const { return max_candidates_; }

    std::size_t size() const { return order_.size(); }
    Index point(std::size_t slot) const { return order_[slot]; }
    std::span<const Index> points_in_cell_order() const { return order_; }
    int cells(int k) const { return n_[k]; }
    double cell_width(int k) const { return width_[k]; }
    std::size_t heap_bytes() const { return capacity_bytes_of(cell_start_, order_, xs_, cell_of_); }

  private:
    // Per axis, the cells to visit around a query and the shift added to (p - x_j) for each.
    struct AxisCells {
        std::array<int, 3> first{};
        std::array<int, 3> last{};
        std::array<double, 3> shift{};
        int runs = 0;
        void add(int f, int l, double s) {
            first[runs] = f;
            last[runs] = l;
            shift[runs] = s;
            ++runs;
        }
    };

    bool axis_cells(int k, double q, AxisCells& out) const;

    template <bool MinImage, bool Shifted, class F>
    void scan(const Vec<Dim>& q, std::size_t from, std::size_t to, const Vec<Dim>& shift, F& f) const;

    Box<Dim> box_{};
    std::array<int, Dim> n_{};
    std::array<double, Dim> origin_{};
    std::array<double, Dim> width_{};
    std::array<double, Dim> inv_width_{};
    std::array<bool, Dim> min_image_{};  // periodic axis with fewer than 2 reach + 1 cells
    bool any_min_image_ = false;
    std::size_t max_candidates_ = 0;
    std::vector<Index> cell_start_;      // CSR over cells: points of cell c are slots [cell_start_[c], cell_start_[c+1])
    std::vector<Index> order_;           // slot -> point index
    std::vector<Vec<Dim>> xs_;           // positions in slot order, wrapped on periodic axes
    std::vector<Index> cell_of_;         // scratch: cell of each point during build
};

// For particles i < n_query: every j != i (any particle) with |x_i - x_j| < scale * max(h_i, h_j).
//
// Lists are stored as CSR (offsets + indices) and each is sorted by ascending j, so the result
// depends only on the positions and h, never on the number of threads or the build history.
// A build counts the lists, then writes them in place: the indices are held once, in exactly the
// capacity the largest build needed.
template <int Dim>
class NeighborList {
  public:
    // Cell size scale * max(h). Throws std::invalid_argument if h and x differ in size,
    // n_query > x.size() or scale <= 0.
    void build(const Box<Dim>& box, const std::vector<Vec<Dim>>& x, const std::vector<double>& h,
               std::size_t n_query, double scale);
    std::span<const Index> of(std::size_t i) const {  // sorted ascending (deterministic sums)
        return {indices_.data() + offsets_[i], offsets_[i + 1] - offsets_[i]};
    }
    std::size_t n_query() const { return offsets_.empty() ? 0 : offsets_.size() - 1; }
    std::size_t total_pairs() const { return indices_.size(); }

    std::span<const std::size_t> offsets() const { return offsets_; }
    std::span<const Index> indices() const { return indices_; }
    std::size_t max_neighbors() const { return max_neighbors_; }
    const CellList<Dim>& cell_list() const { return cells_; }
    // The lists themselves, the cell list with the cutoffs that builds them, and the per-thread candidate buffers.
    MemoryUsage memory_usage() const {
        return {{"neighbour lists", capacity_bytes_of(offsets_, indices_)},
                {"cell list", cells_.heap_bytes() + capacity_bytes(cut2_)},
                {"list build buffers", capacity_bytes(thread_scratch_)}};
    }

  private:
    CellList<Dim> cells_;
    std::vector<double> cut2_;             // (scale h_j)^2 in cell-list slot order
    std::vector<std::size_t> offsets_;     // n_query + 1 entries
    std::vector<Index> indices_;
    std::vector<std::vector<Index>> thread_scratch_;  // per-thread candidates of one query
    std::size_t max_neighbors_ = 0;
};

template <int Dim>
bool CellList<Dim>::axis_cells(int k, double q, AxisCells& out) const {
    const int n = n_[k];
    out.runs = 0;
    if (min_image_[k]) {
        out.add(0, n - 1, 0.0);
        return true;
    }
    const double t = std::floor((q - origin_[k]) * inv_width_[k]);
    if (box_.periodic[k]) {
        const int c = static_cast<int>(std::clamp(t, 0.0, static_cast<double>(n - 1)));
        const double L = box_.length(k);
        if (c < reach) {
            out.add(n + c - reach, n - 1, L);
            out.add(0, c + reach, 0.0);
        } else if (c + reach > n - 1) {
            out.add(c - reach, n - 1, 0.0);
            out.add(0, c + reach - n, -L);
        } else {
            out.add(c - reach, c + reach, 0.0);
        }
        return true;
    }
    const int c = static_cast<int>(std::clamp(t, -(reach + 1.0), static_cast<double>(n + reach)));
    if (c + reach < 0 || c - reach > n - 1) return false;
    out.add(std::max(c - reach, 0), std::min(c + reach, n - 1), 0.0);
    return true;
}

// Without a shift (most runs) the zero is not added: r2 is the same either way.
template <int Dim>
template <bool MinImage, bool Shifted, class F>
void CellList<Dim>::scan(const Vec<Dim>& q, std::size_t from, std::size_t to, const Vec<Dim>& shift, F& f) const {
    for (std::size_t s = from; s < to; ++s) {
        const Vec<Dim>& xj = xs_[s];
        double r2 = 0.0;
        for (int k = 0; k < Dim; ++k) {
            double d = q[k] - xj[k];
            if constexpr (MinImage) {
                if (min_image_[k]) {
                    const double L = box_.length(k);
                    d -= L * std::nearbyint(d / L);
                } else {
                    d += shift[k];
                }
            } else if constexpr (Shifted) {
                d += shift[k];
            }
            r2 = k == 0 ? d * d : r2 + d * d;  // 0 + d² is d² exactly
        }
        f(s, r2);
    }
}

template <int Dim>
template <class F>
void CellList<Dim>::for_each_candidate(const Vec<Dim>& p, F&& f) const {
    if (order_.empty()) return;
    Vec<Dim> q = p;
    box_.wrap(q);
    std::array<AxisCells, Dim> ax;
    for (int k = 0; k < Dim; ++k)
        if (!axis_cells(k, q[k], ax[k])) return;

    // Along axis 0 a run of adjacent cells is one contiguous range of slots.
    auto visit_row = [&](std::size_t row, Vec<Dim> shift) {
        const AxisCells& a0 = ax[0];
        for (int r = 0; r < a0.runs; ++r) {
            shift[0] = a0.shift[r];
            const std::size_t from = static_cast<std::size_t>(cell_start_[row + static_cast<std::size_t>(a0.first[r])]);
            const std::size_t to = static_cast<std::size_t>(cell_start_[row + static_cast<std::size_t>(a0.last[r]) + 1]);
            bool shifted = false;
            for (int k = 0; k < Dim; ++k) shifted = shifted || shift[k] != 0.0;
            if (any_min_image_) scan<true, true>(q, from, to, shift, f);
            else if (shifted) scan<false, true>(q, from, to, shift, f);
            else scan<false, false>(q, from, to, shift, f);
        }
    };
    Vec<Dim> shift{};
    if constexpr (Dim == 1) {
        visit_row(0, shift);
    } else if constexpr (Dim == 2) {
        for (int r1 = 0; r1 < ax[1].runs; ++r1) {
            shift[1] = ax[1].shift[r1];
            for (int c1 = ax[1].first[r1]; c1 <= ax[1].last[r1]; ++c1)
                visit_row(static_cast<std::size_t>(c1) * static_cast<std::size_t>(n_[0]), shift);
        }
    } else {
        static_assert(Dim == 3, "CellList supports 1, 2 and 3 dimensions");
        for (int r2 = 0; r2 < ax[2].runs; ++r2) {
            shift[2] = ax[2].shift[r2];
            for (int c2 = ax[2].first[r2]; c2 <= ax[2].last[r2]; ++c2) {
                for (int r1 = 0; r1 < ax[1].runs; ++r1) {
                    shift[1] = ax[1].shift[r1];
                    for (int c1 = ax[1].first[r1]; c1 <= ax[1].last[r1]; ++c1) {
                        const std::size_t row = (static_cast<std::size_t>(c2) * static_cast<std::size_t>(n_[1]) +
                                                 static_cast<std::size_t>(c1)) * static_cast<std::size_t>(n_[0]);
                        visit_row(row, shift);
                    }
                }
            }
        }
    }
}

}  // namespace disph
