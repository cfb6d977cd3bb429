// Wall particles: placement behind each wall side, marker neighbour lists, and the marker update (docs/method.md §3).
#include "disph/boundary/walls.hpp"

#include "disph/boundary/marker_kern.hpp"
#include "disph/kernels/kernel.hpp"
#include "disph/neighbors/neighbor_list.hpp"
#include "disph/parallel/loops.hpp"
#include "disph/scenario/wall_lattice.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace disph {
namespace {

// Calls f(kernel, k, w, marker neighbours) for every wall particle k (particle index w), in parallel.
template <int Dim, class F>
void for_each_wall(const WallSet<Dim>& walls, std::size_t n_fluid, kernels::KernelType kernel, F&& f) {
    const std::size_t nw = walls.size();
    kernels::with_kernel<Dim>(kernel, [&](auto K) {
#pragma omp parallel for schedule(dynamic, parallel::heavy_chunk) if (parallel::split_heavy(nw))
        for (std::size_t k = 0; k < nw; ++k) f(K, k, n_fluid + k, walls.marker_neighbors_of(k));
    });
}

}  // namespace

template <int Dim>
WallSet<Dim> build_walls(const Scenario& sc, const Box<Dim>& box, Particles<Dim>& p) {
    WallSet<Dim> walls;
    std::array<std::array<const SideSpec*, 2>, Dim> wall_side{};
    bool any = false;
    for (int k = 0; k < Dim; ++k) {
        const auto& b = sc.boundaries[k];
        if (b.lower.type == SideSpec::Type::wall) wall_side[k][0] = &b.lower, any = true;
        if (b.upper.type == SideSpec::Type::wall) wall_side[k][1] = &b.upper, any = true;
    }
    if (!any) return walls;

    const std::size_t n_fluid = p.n_fluid;
    const auto fluid_h = std::span(p.h).first(n_fluid);
    const double h_min = fluid_h.empty() ? 0.0 : *std::min_element(fluid_h.begin(), fluid_h.end());
    const double h_max = fluid_h.empty() ? 0.0 : *std::max_element(fluid_h.begin(), fluid_h.end());
    const WallLattice lattice = wall_lattice(sc, h_min / sc.numerics.h_factor, h_max);
    walls.spacing = lattice.spacing;
    const double h_wall = sc.numerics.h_factor * lattice.mean_spacing(Dim);
    std::uint64_t next_id = n_fluid;
    for (const Vec<Dim>& x : wall_points<Dim>(sc, lattice)) {
        // The marker is the mirror image through every face the point lies behind (docs/method.md §3.4).
        // Behind several faces (an edge or a corner) the particle moves along all of them: a velocity component
        // normal to one of its faces is zero, the others are the mean of its faces' (a lid's speed must not
        // push into the side wall it meets). The last face gives the slip and thermal conditions.
        Vec<Dim> offset{}, vw{};
        std::array<bool, Dim> beyond{};
        const SideSpec* side = nullptr;
        int faces = 0;
        for (int k = 0; k < Dim; ++k) {
            const bool lower = x[k] < box.lo[k], upper = x[k] >= box.hi[k];
            if (!lower && !upper) continue;
            const double d = lower ? box.lo[k] - x[k] : x[k] - box.hi[k];  // distance behind the face
            offset[k] = 2.0 * d * (lower ? -1.0 : 1.0);                     // 2 d n, n out of the fluid
            beyond[k] = true;
            side = wall_side[k][lower ? 0 : 1];
            for (int a = 0; a < Dim; ++a) vw[a] += side->wall_velocity[a];
            ++faces;
        }
        vw *= 1.0 / faces;
        for (int k = 0; k < Dim; ++k)
            if (beyond[k]) vw[k] = 0.0;
        walls.marker.push_back(x - offset);
        walls.mirror_offset.push_back(offset);
        walls.normal_axis.push_back(beyond);
        walls.wall_velocity.push_back(vw);
        walls.no_slip.push_back(side->velocity == SideSpec::Velocity::no_slip);
        walls.isothermal.push_back(side->thermal == SideSpec::Thermal::isothermal);
        walls.wall_temperature.push_back(side->temperature);
        const std::size_t w = p.size();
        p.resize(w + 1);
        p.x[w] = x;
        p.v[w] = vw;
        p.h[w] = h_wall;
        p.id[w] = next_id++;
        p.material[w] = -1;
        p.balsara[w] = 1.0;
    }
    walls.pressure_increment.assign(walls.size(), 0.0);
    return walls;
}

template <int Dim>
void build_marker_neighbors(WallSet<Dim>& walls, const Box<Dim>& box, const Particles<Dim>& p, double scale) {
    const std::size_t nw = walls.size();
    walls.marker_offsets.assign(nw + 1, 0);
    walls.marker_neighbors.clear();
    if (nw == 0) return;
    double h_max = 0.0;
    for (std::size_t k = 0; k < nw; ++k) h_max = std::max(h_max, p.h[p.n_fluid + k]);
    CellList<Dim> cells;
    cells.build(box, p.x, 0, p.n_fluid, scale * h_max);
    std::vector<std::vector<Index>> lists(nw);
#pragma omp parallel for schedule(dynamic, parallel::heavy_chunk) if (parallel::split_heavy(nw))
    for (std::size_t k = 0; k < nw; ++k) {
        const double radius = scale * p.h[p.n_fluid + k];
        cells.for_each_within(walls.marker[k], radius, [&](Index j) { lists[k].push_back(j); });
        std::sort(lists[k].begin(), lists[k].end());
    }
    for (std::size_t k = 0; k < nw; ++k) walls.marker_offsets[k + 1] = walls.marker_offsets[k] + lists[k].size();
    walls.marker_neighbors.resize(walls.marker_offsets[nw]);
    for (std::size_t k = 0; k < nw; ++k)
        std::copy(lists[k].begin(), lists[k].end(), walls.marker_neighbors.begin() + static_cast<std::ptrdiff_t>(walls.marker_offsets[k]));
}

template <int Dim>
void update_walls(WallSet<Dim>& walls, const Box<Dim>& box, Particles<Dim>& p, const double* pressure,
                  const Vec<Dim>& body_force, const WallUpdate& opt, kernels::KernelType kernel) {
    for_each_wall(walls, p.n_fluid, kernel, [&](auto K, std::size_t k, std::size_t w, std::span<const Index> js) {
        using Kernel = decltype(K);
        MarkerValues<Dim> mv = interpolate_at_marker<Dim, Kernel>(
            walls.marker[k], p.h[w], js, box, p.x.data(), p.v.data(), p.m.data(), p.rho.data(), pressure,
            p.T.data(), p.cs.data(), opt.shepard);
        if (opt.linear_velocity_temperature)
            linear_velocity_temperature<Dim, Kernel>(walls.marker[k], p.h[w], js, box, p.x.data(), p.v.data(), p.m.data(),
                                                     p.rho.data(), p.T.data(), mv);
        walls.pressure_increment[k] = mv.rho * dot(body_force, walls.mirror_offset[k]);
        const double pw = std::max(mv.P + walls.pressure_increment[k], opt.pressure_floor);
        const double cs2 = mv.cs * mv.cs;
        const double rho_w = cs2 > 0.0 ? mv.rho + (pw - mv.P) / cs2 : mv.rho;  // linearised EOS about the marker
        p.P[w] = pw;
        p.pbar[w] = pw;
        p.Y[w] = pw * mv.volume;
        p.rho[w] = rho_w;
        p.m[w] = rho_w * mv.volume;
        p.cs[w] = mv.cs;
        p.T[w] = walls.isothermal[k] ? 2.0 * walls.wall_temperature[k] - mv.T : mv.T;
        Vec<Dim> vw;
        for (int a = 0; a < Dim; ++a) {
            const bool mirror = walls.no_slip[k] || walls.normal_axis[k][a];
            vw[a] = mirror ? 2.0 * walls.wall_velocity[k][a] - mv.v[a] : mv.v[a];
        }
        p.v[w] = vw;
    });
}

template <int Dim>
void update_wall_smoothed_pressure(const WallSet<Dim>& walls, const Box<Dim>& box, Particles<Dim>& p,
                                   const WallUpdate& opt, kernels::KernelType kernel) {
    for_each_wall(walls, p.n_fluid, kernel, [&](auto K, std::size_t k, std::size_t w, std::span<const Index> js) {
        using Kernel = decltype(K);
        const double pbar_v = interpolate_field_at_marker<Dim, Kernel>(
            walls.marker[k], p.h[w], js, box, p.x.data(), p.m.data(), p.rho.data(), p.pbar.data(), opt.shepard);
        p.pbar[w] = std::max(pbar_v + walls.pressure_increment[k], opt.pressure_floor);
    });
}

template WallSet<2> build_walls(const Scenario&, const Box<2>&, Particles<2>&);
template WallSet<3> build_walls(const Scenario&, const Box<3>&, Particles<3>&);
template void build_marker_neighbors(WallSet<2>&, const Box<2>&, const Particles<2>&, double);
template void build_marker_neighbors(WallSet<3>&, const Box<3>&, const Particles<3>&, double);
template void update_walls(WallSet<2>&, const Box<2>&, Particles<2>&, const double*, const Vec<2>&,
                           const WallUpdate&, kernels::KernelType);
template void update_walls(WallSet<3>&, const Box<3>&, Particles<3>&, const double*, const Vec<3>&,
                           const WallUpdate&, kernels::KernelType);
template void update_wall_smoothed_pressure(const WallSet<2>&, const Box<2>&, Particles<2>&, const WallUpdate&,
                                            kernels::KernelType);
template void update_wall_smoothed_pressure(const WallSet<3>&, const Box<3>&, Particles<3>&, const WallUpdate&,
                                            kernels::KernelType);

}  // namespace disph
