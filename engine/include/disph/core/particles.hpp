// Structure-of-arrays particle storage: fluid particles first, then wall particles (SI units).
#pragma once

#include "disph/core/memory.hpp"
#include "disph/core/vec.hpp"

#include <cstddef>
#include <cstdint>
#include <vector>

namespace disph {

using Index = std::int32_t;

template <int Dim>
struct Particles {
    // Counts: indices [0, n_fluid) are fluid, [n_fluid, size()) are wall particles.
    std::size_t n_fluid = 0;

    std::vector<Vec<Dim>> x;     // position [m]
    std::vector<Vec<Dim>> v;     // velocity [m/s]
    std::vector<Vec<Dim>> a;     // acceleration [m/s^2]
    std::vector<double> m;       // mass [kg]
    std::vector<double> h;       // smoothing length [m]; the kernel support is 2h
    std::vector<double> rho;     // density [kg/m^3]
    std::vector<double> P;       // thermodynamic (EOS) pressure [Pa]
    std::vector<double> pbar;    // smoothed quantity y_i: p̄ = Σ Y_j W_ij for DISPH, ρ for SSPH [Pa or kg/m^3]
    std::vector<double> Y;       // DISPH pressure-volume Y = p ΔV [J]
    std::vector<double> T;       // temperature [K]
    std::vector<double> u;       // specific internal energy [J/kg] (diagnostic)
    std::vector<double> cs;      // sound speed [m/s]
    std::vector<double> gamma_th;// Grüneisen parameter [-]
    std::vector<double> c_V;     // specific heat at constant volume [J/(kg K)]
    std::vector<double> dTdt;    // temperature rate [K/s]
    std::vector<double> drhodt;  // density rate from the DISPH continuity equation [kg/(m^3 s)]
    std::vector<double> divv;    // velocity divergence [1/s]
    std::vector<double> curlv;   // |curl v| [1/s] (Balsara switch)
    std::vector<double> vsig;    // maximum pair signal velocity [m/s]
    std::vector<double> balsara; // Balsara shear-switch factor [-]
    std::vector<std::int32_t> material;  // index into the scenario's material list
    std::vector<std::uint64_t> id;       // persistent particle id

    std::size_t size() const { return x.size(); }
    std::size_t n_wall() const { return size() - n_fluid; }
    bool is_wall(std::size_t i) const { return i >= n_fluid; }

    void resize(std::size_t n) {
        x.resize(n); v.resize(n); a.resize(n);
        for (auto* f : scalar_fields()) f->resize(n);
        material.resize(n); id.resize(n);
    }

    // Volume element ΔV = x_i / y_i of the scheme in use is kept by the caller; ΔV = m/ρ here.
    double volume(std::size_t i) const { return m[i] / rho[i]; }

    std::vector<std::vector<double>*> scalar_fields() { return scalar_fields_of(*this); }
    std::vector<const std::vector<double>*> scalar_fields() const { return scalar_fields_of(*this); }

    std::size_t heap_bytes() const {
        std::size_t bytes = capacity_bytes_of(x, v, a, material, id);
        for (const auto* f : scalar_fields()) bytes += capacity_bytes(*f);
        return bytes;
    }

  private:
    template <class Self>
    static auto scalar_fields_of(Self& s) {
        return std::vector{&s.m, &s.h, &s.rho, &s.P, &s.pbar, &s.Y, &s.T, &s.u, &s.cs, &s.gamma_th, &s.c_V,
                           &s.dTdt, &s.drhodt, &s.divv, &s.curlv, &s.vsig, &s.balsara};
    }
};

}  // namespace disph
