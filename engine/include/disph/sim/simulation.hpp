// The propagator: one time step of SSPH or DISPH written as the list of passes of docs/method.md §2–§4.
#pragma once

#include "disph/boundary/wall_guard.hpp"
#include "disph/boundary/walls.hpp"
#include "disph/core/box.hpp"
#include "disph/core/memory.hpp"
#include "disph/core/particles.hpp"
#include "disph/hydro/pair_view.hpp"
#include "disph/integrate/timestep.hpp"
#include "disph/neighbors/neighbor_list.hpp"
#include "disph/scenario/scenario.hpp"
#include "disph/sim/diagnostics.hpp"
#include "disph/sim/materials.hpp"

#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

namespace disph {

// A run stopped for a physical or numerical reason; `reason` is a short stable name for run.json.
class SimulationError : public std::runtime_error {
  public:
    SimulationError(std::string reason, const std::string& message)
        : std::runtime_error(message), reason_(std::move(reason)) {}
    const std::string& reason() const { return reason_; }

  private:
    std::string reason_;
};

template <int Dim>
Box<Dim> make_box(const Scenario& sc);

// The scenario's factors of the diffusive step limits (no per-particle η or k): the viscous factor over the
// full stress's stiffness and both scaled to the kernel's Laplacian, and the variable-inertia factor.
DiffusionLimits diffusion_factors(const Scenario& sc, int dim);

template <int Dim>
class Simulation {
  public:
    // Starts from fluid particles (n_fluid == size()); wall particles are added from the scenario.
    Simulation(const Scenario& sc, Particles<Dim> fluid);
    // Continues from a snapshot holding fluid and wall particles with their rates (io::write_snapshot).
    Simulation(const Scenario& sc, Particles<Dim> state, double time, std::uint64_t step);

    // Diagnostics::thermal_integrated and the rate of the last evaluation, which the next step's trapezoid
    // needs: stored in snapshots so that a restart continues the integral bit for bit.
    struct ThermalLedger {
        double integrated = 0.0;  // [J]
        double rate = 0.0;        // [W]
    };
    ThermalLedger thermal_ledger() const { return {thermal_integrated_, thermal_rate_}; }
    void resume_thermal_ledger(const ThermalLedger& l) {
        thermal_integrated_ = l.integrated;
        thermal_rate_ = l.rate;
        thermal_rate_known_ = true;
    }

    // Σ m/ρ that a fluid filling a closed domain keeps (sim/closed_volume.hpp), 0 where it does not apply;
    // stored in snapshots so that a restart holds the same value.
    double closed_volume() const { return closed_volume_; }
    // Particles::u = u(ρ_i, T_i) from the EOS for every fluid particle (T is the state; u is written to snapshots).
    void fill_internal_energy();
    void resume_closed_volume(double v) {
        if (closed_volume_ > 0.0) closed_volume_ = v;
    }
    // p_ref of the relative pressure force (/numerics/pressure_force), 0 where the force uses the absolute
    // pressure; stored in snapshots so that a restart holds the same value.
    double pressure_reference() const { return pressure_reference_; }
    void resume_pressure_reference(double p) {
        if (pressure_reference_ > 0.0) pressure_reference_ = p;
    }

  private:
    Simulation(const Scenario& sc, Particles<Dim> particles, bool restart);

  public:

    // Largest stable step, clipped so that the run lands exactly on t_next (an output or the end).
    TimeStep next_timestep(double t_next, Limiter clip_reason) const;
    // Kick–drift–kick leapfrog with predicted T, ρ, v for the force evaluation (see docs/physics.md).
    void advance(const TimeStep& ts);

    double time() const { return time_; }
    std::uint64_t step() const { return step_; }
    const Particles<Dim>& particles() const { return p_; }
    const Box<Dim>& box() const { return box_; }
    const WallSet<Dim>& walls() const { return walls_; }
    const std::vector<Material>& materials() const { return materials_; }
    std::size_t neighbor_pairs() const { return neighbors_.total_pairs(); }
    double neighbor_skin() const { return skin_; }  // of the current lists
    // Heap bytes held by component, from the containers' capacities (docs/performance.md, "Memory per particle").
    MemoryUsage memory_usage() const;
    Diagnostics diagnostics() const;

  private:
    void evaluate();                  // state -> P, Y, p̄, a, dT/dt, dρ/dt
    void update_neighbors();
    void update_smoothing_lengths();  // Newton on (2h)^D n̄(h) = (2 h_factor)^D
    void ssph_density();              // ρ = Σ m W, P = EOS(ρ, T)
    void disph_iterative_Y();         // Hosono et al. 2013 fixed point on p = Σ Y(p) W
    void disph_continuity_Y();        // docs/method.md §4: ρ from continuity, P = EOS(ρ, T), Y = P m/ρ, p̄ = Σ Y W
    void smooth(hydro::Weight weight);      // y = Σ x W, divergence and curl sums
    void update_walls_from(const std::vector<double>& pressure);
    WallUpdate wall_options() const;
    void eos_at(std::size_t i);       // P, c_s, γ_th, c_V from ρ_i, T_i
    void check_pressure_positive() const;
    void wall_pressure_factors();
    void shear_switch();              // Balsara factors
    void forces();                    // pressure, artificial viscosity, gravity
    void transport();                 // physical viscosity and heat conduction (docs/method.md §2.4, §2.5)
    void scale_inertia();             // variable inertia method: a /= ξ
    bool conducts() const;
    bool transports() const;          // viscosity or conduction: the transport pass runs
    void temperature_rate();          // docs/method.md §2: adiabatic, AV, conduction and viscous-heating terms
    void check_finite() const;
    void check_walls() const;         // wall-penetration if a fluid particle lies beyond a wall face
    void shift(double dt);            // particle shifting: displacement_ and the first-order field changes
    bool continuity_density() const;  // ρ is a state variable (the continuity schemes ③ and ④)
    bool shifts_density() const;      // shifting changes ρ (the continuity schemes)
    void conserve_shifted_volume();   // the shifted densities keep Σ m/ρ
    double fluid_volume() const;      // Σ m/ρ over fluid particles [m^Dim], summed in index order
    void keep_closed_volume();        // one factor on all ρ restores closed_volume_
    void hold_floor_density();        // no particle's (ρ, T) below the pressure floor (continuity schemes)
    bool relative_pressure_force(bool closed) const;  // /numerics/pressure_force resolved for this scene
    double lowest_fluid_pressure() const;
    void relative_pressure_factors();  // the force's P_i/y_i² with P_i − p_ref
    double max_speed() const;         // max |v_i| over fluid particles [m/s]
    double thermal_energy() const;    // Σ m u(ρ, T) from the EOS [J]
    double thermal_rate() const;      // Σ (−P ΔV ∇·v + m Φ + Q) of the last evaluation [W]
    double c_V_of(std::size_t i) const;
    bool adaptive_h() const { return sc_.numerics.smoothing_length == NumericsSpec::SmoothingLength::adaptive; }

    Scenario sc_;
    std::vector<Material> materials_;
    Box<Dim> box_;
    Particles<Dim> p_;
    WallSet<Dim> walls_;
    NeighborList<Dim> neighbors_;
    std::vector<Vec<Dim>> x_at_build_;
    std::vector<double> h_at_build_;  // with adaptive h only
    double max_displacement_ = 0.0;   // since the last neighbour-list build
    double skin_ = 0.0;               // Verlet skin of the current lists (sim/verlet_skin.hpp)
    std::uint64_t steps_since_build_ = 0;
    Vec<Dim> gravity_{};
    bool disph_ = true;
    double time_ = 0.0;
    std::uint64_t step_ = 0;
    int iterations_ = 0;
    double thermal_rate_ = 0.0;        // thermal_rate() at the last evaluation [W]
    bool thermal_rate_known_ = false;  // false after a restart until the first evaluation
    double thermal_integrated_ = 0.0;  // Diagnostics::thermal_integrated [J]
    double closed_volume_ = 0.0;       // closed_volume()
    double pressure_reference_ = 0.0;  // pressure_reference()
    // Scratch, one entry per particle.
    std::vector<double> y_, p_over_y2_, av_heating_, gradh_;
    std::vector<double> p_iter_;               // the DISPH iteration's pressure, with disph-iterative only
    std::vector<Vec<Dim>> v_half_;
    std::vector<double> T_old_, rho_old_, dTdt_old_, drhodt_old_;
    // With viscosity or conduction (transports()) only:
    std::vector<double> eta_, kappa_;          // per fluid particle η [Pa s], k [W/(m K)]
    std::vector<double> transport_heat_;       // m c_V dT/dt of conduction and viscous heating [W]
    std::vector<double> laplacian_moment_;     // N_i of the normalised Brookshaw sums (1 without)
    std::vector<double> correction_;           // C_i = M_i⁻¹ per fluid particle, with /numerics/gradient_correction
    WallFaces<Dim> faces_;
    std::uint64_t wall_limited_ = 0;           // Diagnostics::wall_limited of the last step
    // With /numerics/shifting: δr_i of the coming step (its δr_i·∇ρ, δr_i·∇T, δr_i·∇v: see shift()).
    std::vector<Vec<Dim>> displacement_;
    std::vector<Vec<Dim>> density_gradient_;  // ⟨∇ρ⟩_i, with /numerics/density_diffusion only
};

}  // namespace disph
