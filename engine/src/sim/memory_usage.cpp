// The memory report of a simulation: heap bytes by component, from the containers' capacities.
#include "disph/sim/simulation.hpp"

namespace disph {

template <int Dim>
MemoryUsage Simulation<Dim>::memory_usage() const {
    MemoryUsage usage{{"particle fields", p_.heap_bytes()}};
    for (const MemoryItem& item : neighbors_.memory_usage()) usage.push_back(item);
    usage.push_back({"list rebuild check", capacity_bytes_of(x_at_build_, h_at_build_)});
    usage.push_back({"step scratch",
                     capacity_bytes_of(y_, p_over_y2_, av_heating_, p_iter_, gradh_, v_half_,
                                       T_old_, rho_old_, dTdt_old_, drhodt_old_, eta_, kappa_, transport_heat_,
                                       laplacian_moment_, correction_, displacement_)});
    usage.push_back({"walls", walls_.heap_bytes()});
    return usage;
}

template MemoryUsage Simulation<2>::memory_usage() const;
template MemoryUsage Simulation<3>::memory_usage() const;

}  // namespace disph
