// Walls of fixed particles whose state is set from virtual markers inside the fluid (docs/method.md §3).
//
// Each wall particle w lies outside the domain; its marker is its mirror image through the wall
// (through every wall it lies beyond, at corners). Fluid fields are interpolated at the marker with
// the Shepard-corrected kernel W̄ = W / Σ ΔV W (wall_correction) or the plain kernel sum, and
//   p_w = p̄_v + 2 d ρ̄_v (F·n),   Y_w = p_w ΔV_w,   ΔV_w = ΔV_v,
// with n the unit normal out of the fluid; no-slip walls mirror the velocity, free-slip walls only its
// normal part; adiabatic walls copy T_v, isothermal walls set T_w = 2 T_wall − T_v.
// ΔV_w is the fluid's volume element interpolated at the marker (m/ρ: Δx^D/S for SSPH and the
// iterative DISPH, whose ρ is a kernel sum, Δx^D for the continuity schemes), and the smoothed DISPH
// pressure of a wall is p̄_v plus the same hydrostatic increment: a wall particle then carries the
// state of the fluid it continues, so a uniform fluid feels no net force from it (docs/physics.md).
#pragma once

#include "disph/core/box.hpp"
#include "disph/core/memory.hpp"
#include "disph/core/particles.hpp"
#include "disph/scenario/scenario.hpp"

#include <array>
#include <cstdint>
#include <span>
#include <vector>

namespace disph {

template <int Dim>
struct WallSet {
    // Per wall particle k (particle index n_fluid + k).
    std::vector<Vec<Dim>> marker;          // virtual marker position x_v
    std::vector<Vec<Dim>> mirror_offset;   // Σ_walls 2 d n: p_w = p̄_v + ρ̄_v F·offset
    std::vector<std::array<bool, Dim>> normal_axis;  // axes along which the particle lies beyond a wall
    std::vector<Vec<Dim>> wall_velocity;   // velocity of the wall surface
    std::vector<std::uint8_t> no_slip;
    std::vector<std::uint8_t> isothermal;
    std::vector<double> wall_temperature;
    double spacing = 0.0;                  // Δx_w
    std::vector<double> pressure_increment;  // 2 d ρ̄_v (F·n) of the last update [Pa]

    // Fluid neighbours of each marker (CSR, sorted), rebuilt with the fluid neighbour list.
    std::vector<std::size_t> marker_offsets;
    std::vector<Index> marker_neighbors;

    std::span<const Index> marker_neighbors_of(std::size_t k) const {
        return {marker_neighbors.data() + marker_offsets[k], marker_offsets[k + 1] - marker_offsets[k]};
    }
    std::size_t size() const { return marker.size(); }
    bool empty() const { return marker.empty(); }
    std::size_t heap_bytes() const {
        return capacity_bytes_of(marker, mirror_offset, normal_axis, wall_velocity, no_slip, isothermal,
                                 wall_temperature, pressure_increment, marker_offsets, marker_neighbors);
    }
};

// Appends wall particles for every wall side of the scenario to p (after its fluid particles).
template <int Dim>
WallSet<Dim> build_walls(const Scenario& sc, const Box<Dim>& box, Particles<Dim>& p);

// Collects the fluid particles within scale·h_w of each marker.
template <int Dim>
void build_marker_neighbors(WallSet<Dim>& walls, const Box<Dim>& box, const Particles<Dim>& p, double scale);

struct WallUpdate {
    bool shepard = true;             // wall_correction
    double pressure_floor = 0.0;
    bool linear_velocity_temperature = false;  // linear least-squares v and T at the markers (viscosity, conduction)
};

// Sets P, p̄ = P, Y, ρ, m, c_s, T and v of every wall particle from its marker. `pressure` is the fluid
// pressure to interpolate (the EOS pressure, or the current iterate of the DISPH iteration).
template <int Dim>
void update_walls(WallSet<Dim>& walls, const Box<Dim>& box, Particles<Dim>& p, const double* pressure,
                  const Vec<Dim>& body_force, const WallUpdate& opt, kernels::KernelType kernel);

// Sets the smoothed pressure of every wall particle, p̄_w = p̄_v + 2 d ρ̄_v (F·n), from the fluid's p̄
// (after the smoothing pass of the continuity schemes; update_walls must have run this step).
template <int Dim>
void update_wall_smoothed_pressure(const WallSet<Dim>& walls, const Box<Dim>& box, Particles<Dim>& p,
                                   const WallUpdate& opt, kernels::KernelType kernel);

}  // namespace disph
