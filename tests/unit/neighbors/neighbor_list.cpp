#include "disph/neighbors/neighbor_list.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <functional>
#include <random>
#include <stdexcept>
#include <vector>

#ifdef _OPENMP
#include <omp.h>
#endif

using namespace disph;

namespace {

// Minimum-image squared distance for points anywhere, also several periods away from the box.
template <int Dim>
double min_image_r2(const Box<Dim>& box, const Vec<Dim>& p, const Vec<Dim>& q) {
    double r2 = 0.0;
    for (int k = 0; k < Dim; ++k) {
        double d = p[k] - q[k];
        if (box.periodic[k]) d -= box.length(k) * std::nearbyint(d / box.length(k));
        r2 += d * d;
    }
    return r2;
}

template <int Dim>
std::vector<std::vector<Index>> brute_force(const Box<Dim>& box, const std::vector<Vec<Dim>>& x,
                                            const std::vector<double>& h, std::size_t n_query, double scale) {
    std::vector<std::vector<Index>> lists(n_query);
    for (std::size_t i = 0; i < n_query; ++i)
        for (std::size_t j = 0; j < x.size(); ++j) {
            if (j == i) continue;
            const double c = scale * std::max(h[i], h[j]);
            if (norm2(box.separation(x[i], x[j])) < c * c) lists[i].push_back(static_cast<Index>(j));
        }
    return lists;
}

template <int Dim>
void require_equal_to_brute_force(const NeighborList<Dim>& nl, const Box<Dim>& box, const std::vector<Vec<Dim>>& x,
                                  const std::vector<double>& h, std::size_t n_query, double scale) {
    const auto ref = brute_force(box, x, h, n_query, scale);
    REQUIRE(nl.n_query() == n_query);
    std::size_t total = 0, mismatches = 0;
    for (std::size_t i = 0; i < n_query; ++i) {
        const auto got = nl.of(i);
        total += ref[i].size();
        if (!std::equal(got.begin(), got.end(), ref[i].begin(), ref[i].end())) ++mismatches;
    }
    CHECK(mismatches == 0);
    CHECK(nl.total_pairs() == total);
}

template <int Dim>
std::vector<Vec<Dim>> random_points(std::size_t n, const Vec<Dim>& lo, const Vec<Dim>& hi, std::mt19937_64& rng) {
    std::vector<Vec<Dim>> x(n);
    for (auto& p : x)
        for (int k = 0; k < Dim; ++k) p[k] = std::uniform_real_distribution<double>(lo[k], hi[k])(rng);
    return x;
}

template <int Dim>
Box<Dim> make_box(double L, std::array<bool, Dim> periodic) {
    Box<Dim> box;
    for (int k = 0; k < Dim; ++k) {
        box.lo[k] = -0.25 * L;
        box.hi[k] = 0.75 * L;
    }
    box.periodic = periodic;
    return box;
}

#ifdef _OPENMP
// Runs f with n OpenMP threads and restores the previous setting.
template <class F>
void with_threads(int n, F&& f) {
    const int before = omp_get_max_threads();
    omp_set_num_threads(n);
    f();
    omp_set_num_threads(before);
}
#else
template <class F>
void with_threads(int, F&& f) { f(); }
#endif

}  // namespace

TEST_CASE("NeighborList 3-D, fully periodic box: lists equal the brute-force minimum-image search", "[neighbors]") {
    std::mt19937_64 rng(1);
    const auto box = make_box<3>(1.0, {true, true, true});
    const auto x = random_points<3>(3000, box.lo, box.hi, rng);
    const std::vector<double> h(x.size(), 0.07);
    NeighborList<3> nl;
    nl.build(box, x, h, x.size(), 2.0);
    require_equal_to_brute_force(nl, box, x, h, x.size(), 2.0);
    CHECK(nl.total_pairs() > 20 * x.size());
}

TEST_CASE("NeighborList 2-D, fully periodic box: lists equal the brute-force minimum-image search", "[neighbors]") {
    std::mt19937_64 rng(2);
    const auto box = make_box<2>(1.0, {true, true});
    const auto x = random_points<2>(3000, box.lo, box.hi, rng);
    const std::vector<double> h(x.size(), 0.03);
    NeighborList<2> nl;
    nl.build(box, x, h, x.size(), 2.0);
    require_equal_to_brute_force(nl, box, x, h, x.size(), 2.0);
    CHECK(nl.total_pairs() > 20 * x.size());
}

TEST_CASE("NeighborList on periodic boxes 1.5 to 4.5 support radii wide (one to four cells) equals brute force",
          "[neighbors][periodic]") {
    const double h = 0.1, scale = 2.0, radius = scale * h;
    const double width = GENERATE(1.5, 2.0, 2.5, 3.0, 3.5, 4.5);
    std::mt19937_64 rng(static_cast<std::uint64_t>(width * 10));

    SECTION("3-D, every axis narrow") {
        const auto box = make_box<3>(width * radius, {true, true, true});
        const auto x = random_points<3>(400, box.lo, box.hi, rng);
        const std::vector<double> hs(x.size(), h);
        NeighborList<3> nl;
        nl.build(box, x, hs, x.size(), scale);
        require_equal_to_brute_force(nl, box, x, hs, x.size(), scale);
    }
    SECTION("3-D, one narrow periodic axis in a wide periodic box") {
        Box<3> box = make_box<3>(8.0 * radius, {true, true, true});
        box.hi[1] = box.lo[1] + width * radius;
        const auto x = random_points<3>(1500, box.lo, box.hi, rng);
        const std::vector<double> hs(x.size(), h);
        NeighborList<3> nl;
        nl.build(box, x, hs, x.size(), scale);
        require_equal_to_brute_force(nl, box, x, hs, x.size(), scale);
    }
    SECTION("2-D, narrow periodic x, non-periodic y") {
        Box<2> box = make_box<2>(10.0 * radius, {true, false});
        box.hi[0] = box.lo[0] + width * radius;
        const auto x = random_points<2>(600, box.lo, box.hi, rng);
        const std::vector<double> hs(x.size(), h);
        NeighborList<2> nl;
        nl.build(box, x, hs, x.size(), scale);
        require_equal_to_brute_force(nl, box, x, hs, x.size(), scale);
    }
}

TEST_CASE("NeighborList with walls outside a partly periodic box: fluid queries see fluid and wall particles",
          "[neighbors][walls]") {
    std::mt19937_64 rng(3);
    const double h = 0.02, scale = 2.0, layer = 3.0 * scale * h;

    SECTION("2-D, periodic x, walls below and above in y") {
        const auto box = make_box<2>(1.0, {true, false});
        auto x = random_points<2>(2500, box.lo, box.hi, rng);
        const std::size_t n_fluid = x.size();
        for (const auto& w : random_points<2>(400, {{box.lo[0], box.lo[1] - layer}}, {{box.hi[0], box.lo[1]}}, rng))
            x.push_back(w);
        for (const auto& w : random_points<2>(400, {{box.lo[0], box.hi[1]}}, {{box.hi[0], box.hi[1] + layer}}, rng))
            x.push_back(w);
        const std::vector<double> hs(x.size(), h);
        NeighborList<2> nl;
        nl.build(box, x, hs, n_fluid, scale);
        require_equal_to_brute_force(nl, box, x, hs, n_fluid, scale);
        std::size_t fluid_wall = 0;
        for (std::size_t i = 0; i < n_fluid; ++i)
            for (const Index j : nl.of(i)) fluid_wall += static_cast<std::size_t>(j) >= n_fluid;
        CHECK(fluid_wall > 0);
    }
    SECTION("3-D, periodic x and y, wall slab below in z, open above") {
        const auto box = make_box<3>(0.5, {true, true, false});
        auto x = random_points<3>(3000, box.lo, box.hi, rng);
        const std::size_t n_fluid = x.size();
        for (const auto& w : random_points<3>(1500, {{box.lo[0], box.lo[1], box.lo[2] - layer}},
                                              {{box.hi[0], box.hi[1], box.lo[2]}}, rng))
            x.push_back(w);
        const std::vector<double> hs(x.size(), h);
        NeighborList<3> nl;
        nl.build(box, x, hs, n_fluid, scale);
        require_equal_to_brute_force(nl, box, x, hs, n_fluid, scale);
    }
}

TEST_CASE("NeighborList with variable h uses the pair criterion |x_ij| < scale max(h_i, h_j)", "[neighbors]") {
    std::mt19937_64 rng(4);
    std::uniform_real_distribution<double> hdist(0.01, 0.05);

    SECTION("3-D periodic") {
        const auto box = make_box<3>(1.0, {true, true, true});
        const auto x = random_points<3>(3000, box.lo, box.hi, rng);
        std::vector<double> h(x.size());
        for (auto& v : h) v = hdist(rng);
        NeighborList<3> nl;
        nl.build(box, x, h, x.size(), 2.0);
        require_equal_to_brute_force(nl, box, x, h, x.size(), 2.0);

        std::size_t asymmetric = 0;
        for (std::size_t i = 0; i < x.size(); ++i)
            for (const Index j : nl.of(i)) {
                const auto back = nl.of(static_cast<std::size_t>(j));
                asymmetric += !std::binary_search(back.begin(), back.end(), static_cast<Index>(i));
            }
        CHECK(asymmetric == 0);
    }
    SECTION("2-D, periodic x, non-periodic y, walls with their own h") {
        const auto box = make_box<2>(1.0, {true, false});
        auto x = random_points<2>(2000, box.lo, box.hi, rng);
        const std::size_t n_fluid = x.size();
        for (const auto& w : random_points<2>(500, {{box.lo[0], box.lo[1] - 0.2}}, {{box.hi[0], box.lo[1]}}, rng))
            x.push_back(w);
        std::vector<double> h(x.size());
        for (auto& v : h) v = hdist(rng);
        NeighborList<2> nl;
        nl.build(box, x, h, n_fluid, 2.0);
        require_equal_to_brute_force(nl, box, x, h, n_fluid, 2.0);
    }
}

TEST_CASE("NeighborList lists are strictly ascending and never contain the particle itself", "[neighbors]") {
    std::mt19937_64 rng(5);
    const auto box = make_box<3>(1.0, {true, false, true});
    const auto x = random_points<3>(4000, box.lo, box.hi, rng);
    std::vector<double> h(x.size());
    for (auto& v : h) v = std::uniform_real_distribution<double>(0.02, 0.04)(rng);
    NeighborList<3> nl;
    nl.build(box, x, h, x.size(), 2.0);
    std::size_t unsorted = 0, self = 0;
    for (std::size_t i = 0; i < x.size(); ++i) {
        const auto js = nl.of(i);
        unsorted += std::adjacent_find(js.begin(), js.end(), std::greater_equal<Index>()) != js.end();
        self += std::count(js.begin(), js.end(), static_cast<Index>(i));
    }
    CHECK(unsorted == 0);
    CHECK(self == 0);
}

TEST_CASE("NeighborList is bitwise identical at 1 and 2 threads and after rebuilding", "[neighbors][threads]") {
    std::mt19937_64 rng(6);
    const auto box = make_box<3>(1.0, {true, true, false});
    auto x = random_points<3>(20000, box.lo, box.hi, rng);
    std::vector<double> h(x.size());
    for (auto& v : h) v = std::uniform_real_distribution<double>(0.01, 0.03)(rng);

    NeighborList<3> one, two;
    with_threads(1, [&] { one.build(box, x, h, x.size() - 1000, 2.0); });
    with_threads(2, [&] { two.build(box, x, h, x.size() - 1000, 2.0); });
    const auto o1 = one.offsets(), o2 = two.offsets();
    const auto i1 = one.indices(), i2 = two.indices();
    CHECK(std::equal(o1.begin(), o1.end(), o2.begin(), o2.end()));
    CHECK(std::equal(i1.begin(), i1.end(), i2.begin(), i2.end()));

    // A rebuild of a list that held other lists before gives the same lists.
    auto y = random_points<3>(5000, box.lo, box.hi, rng);
    std::vector<double> hy(y.size(), 0.05);
    two.build(box, y, hy, y.size(), 2.0);
    two.build(box, x, h, x.size() - 1000, 2.0);
    const auto o3 = two.offsets();
    const auto i3 = two.indices();
    CHECK(std::equal(o1.begin(), o1.end(), o3.begin(), o3.end()));
    CHECK(std::equal(i1.begin(), i1.end(), i3.begin(), i3.end()));
}

TEST_CASE("NeighborList on a periodic 3-D lattice with h = 1.44 dx gives every particle the 92 lattice neighbours",
          "[neighbors][lattice]") {
    const int n = 12;
    Box<3> box;
    for (int k = 0; k < 3; ++k) {
        box.lo[k] = 0.0;
        box.hi[k] = n;
        box.periodic[k] = true;
    }
    std::vector<Vec<3>> x;
    for (int c = 0; c < n; ++c)
        for (int b = 0; b < n; ++b)
            for (int a = 0; a < n; ++a) x.push_back(Vec<3>{{a + 0.5, b + 0.5, c + 0.5}});
    const std::vector<double> h(x.size(), 1.44);
    // Lattice vectors with 0 < |v|^2 <= 8 (|v| < 2.88): shells of 6, 12, 8, 6, 24, 24 and 12.
    std::size_t expected = 0;
    for (int a = -3; a <= 3; ++a)
        for (int b = -3; b <= 3; ++b)
            for (int c = -3; c <= 3; ++c) {
                const int r2 = a * a + b * b + c * c;
                expected += r2 > 0 && r2 < 2.88 * 2.88;
            }
    REQUIRE(expected == 92);
    NeighborList<3> nl;
    nl.build(box, x, h, x.size(), 2.0);
    std::size_t wrong = 0;
    for (std::size_t i = 0; i < x.size(); ++i) wrong += nl.of(i).size() != expected;
    CHECK(wrong == 0);
    CHECK(nl.max_neighbors() == expected);
}

TEST_CASE("NeighborList handles no points, no queries and a lone particle", "[neighbors]") {
    const auto box = make_box<2>(1.0, {true, false});
    NeighborList<2> nl;
    nl.build(box, {}, {}, 0, 2.0);
    CHECK(nl.n_query() == 0);
    CHECK(nl.total_pairs() == 0);

    const std::vector<Vec<2>> x{Vec<2>{{0.1, 0.2}}, Vec<2>{{0.15, 0.2}}};
    const std::vector<double> h{0.1, 0.1};
    nl.build(box, x, h, 0, 2.0);
    CHECK(nl.n_query() == 0);
    nl.build(box, {x[0]}, {h[0]}, 1, 2.0);
    CHECK(nl.of(0).empty());
    nl.build(box, x, h, 2, 2.0);
    CHECK(nl.of(0).size() == 1);
    CHECK(nl.of(1).size() == 1);

    CHECK_THROWS_AS(nl.build(box, x, h, 3, 2.0), std::invalid_argument);
    CHECK_THROWS_AS(nl.build(box, x, {0.1}, 1, 2.0), std::invalid_argument);
}

TEST_CASE("CellList::for_each_within visits exactly the brute-force set, once each, for arbitrary query points",
          "[neighbors][cells]") {
    std::mt19937_64 rng(7);
    const double cell = 0.1;

    SECTION("3-D, periodic x and z, points outside the box along y, queries anywhere") {
        const auto box = make_box<3>(1.0, {true, false, true});
        const auto x = random_points<3>(5000, {{box.lo[0], box.lo[1] - 0.3, box.lo[2]}},
                                        {{box.hi[0], box.hi[1] + 0.3, box.hi[2]}}, rng);
        const std::size_t begin = 700, end = 4300;
        CellList<3> cl;
        cl.build(box, x, begin, end, cell);
        REQUIRE(cl.size() == end - begin);
        const auto queries = random_points<3>(2000, {{-2.0, box.lo[1] - 0.6, -2.0}}, {{2.0, box.hi[1] + 0.6, 2.0}}, rng);
        std::size_t mismatches = 0, found = 0;
        for (const auto& p : queries) {
            const double radius = std::uniform_real_distribution<double>(0.0, cell)(rng);
            std::vector<Index> got;
            cl.for_each_within(p, radius, [&](Index j) { got.push_back(j); });
            std::sort(got.begin(), got.end());
            std::vector<Index> ref;
            for (std::size_t j = begin; j < end; ++j)
                if (min_image_r2(box, p, x[j]) < radius * radius) ref.push_back(static_cast<Index>(j));
            mismatches += got != ref;
            found += ref.size();
        }
        CHECK(mismatches == 0);
        CHECK(found > queries.size());
    }
    SECTION("2-D, periodic boxes one to three cells wide") {
        const double width = GENERATE(1.0, 1.7, 2.3, 3.0, 3.4);
        const auto box = make_box<2>(width * cell, {true, true});
        const auto x = random_points<2>(300, box.lo, box.hi, rng);
        CellList<2> cl;
        cl.build(box, x, 0, x.size(), cell);
        const auto queries = random_points<2>(500, {{-1.0, -1.0}}, {{1.0, 1.0}}, rng);
        std::size_t mismatches = 0;
        for (const auto& p : queries) {
            const double radius = std::uniform_real_distribution<double>(0.0, cell)(rng);
            std::vector<Index> got;
            cl.for_each_within(p, radius, [&](Index j) { got.push_back(j); });
            std::sort(got.begin(), got.end());
            std::vector<Index> ref;
            for (std::size_t j = 0; j < x.size(); ++j)
                if (min_image_r2(box, p, x[j]) < radius * radius) ref.push_back(static_cast<Index>(j));
            mismatches += got != ref;
        }
        CHECK(mismatches == 0);
    }
}

TEST_CASE("NeighborList excludes pairs exactly at the cut-off: a 2-D lattice with h = dx has 8 neighbours each",
          "[neighbors][lattice]") {
    const int n = 10;
    Box<2> box;
    box.hi = Vec<2>{{double(n), double(n)}};
    box.periodic = {true, true};
    std::vector<Vec<2>> x;
    for (int b = 0; b < n; ++b)
        for (int a = 0; a < n; ++a) x.push_back(Vec<2>{{a + 0.5, b + 0.5}});
    // |x_ij|^2 = 4 = (2h)^2 exactly for (±2, 0) and (0, ±2): those pairs are outside.
    const std::vector<double> h(x.size(), 1.0);
    NeighborList<2> nl;
    nl.build(box, x, h, x.size(), 2.0);
    std::size_t wrong = 0;
    for (std::size_t i = 0; i < x.size(); ++i) wrong += nl.of(i).size() != 8;
    CHECK(wrong == 0);

    CellList<2> cl;
    cl.build(box, x, 0, x.size(), 1.0);
    std::size_t within = 0;
    cl.for_each_within(x[37], 1.0, [&](Index) { ++within; });
    CHECK(within == 1);
}

TEST_CASE("NeighborList links every pair of a chain spaced just under the cut-off, wherever the cell edges fall",
          "[neighbors][cells]") {
    const std::size_t n = 3000;
    const double h = 0.5, spacing = 2.0 * h * (1.0 - 1e-9);
    std::vector<Vec<2>> x(n);
    for (std::size_t m = 0; m < n; ++m) x[m] = Vec<2>{{0.0, static_cast<double>(m) * spacing}};
    const std::vector<double> hs(n, h);

    SECTION("non-periodic axis") {
        Box<2> box;
        box.hi = Vec<2>{{1.0, 1.0}};
        box.periodic = {true, false};
        NeighborList<2> nl;
        nl.build(box, x, hs, n, 2.0);
        std::size_t wrong = 0;
        for (std::size_t m = 0; m < n; ++m) wrong += nl.of(m).size() != (m == 0 || m + 1 == n ? 1u : 2u);
        CHECK(wrong == 0);
    }
    SECTION("periodic axis closing the chain into a ring") {
        Box<2> box;
        box.hi = Vec<2>{{1.0, static_cast<double>(n) * spacing}};
        box.periodic = {true, true};
        NeighborList<2> nl;
        nl.build(box, x, hs, n, 2.0);
        std::size_t wrong = 0;
        for (std::size_t m = 0; m < n; ++m) wrong += nl.of(m).size() != 2;
        CHECK(wrong == 0);
    }
}
