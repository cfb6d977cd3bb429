// Spectral radius h² λ_max of the normalised Brookshaw Laplacian (transport_kern.hpp) per kernel, lattice and
// h_factor, and the continuum value 2 h² ∫|F| dV, as CSV
// (bench/README.md, "Diffusion stiffness"; written to docs/diffusion-stiffness.csv).
#include "support/lattice_stiffness.hpp"

#include <cstdio>

namespace {

using namespace disph;
using stiffness::LatticeKind;

template <int Dim, class Kernel>
void rows(int grid) {
    for (const LatticeKind lattice : {LatticeKind::cubic, LatticeKind::hexagonal})
        for (int tenth = 10; tenth <= 20; ++tenth) {
            const double h_factor = tenth / 10.0;
            std::printf("%d,%s,%s,%.1f,%.6f,%.6f\n", Dim, stiffness::to_string(lattice).c_str(), Kernel::name,
                        h_factor, stiffness::spectral_radius<Dim, Kernel>(lattice, h_factor, grid),
                        stiffness::continuum_stiffness<Dim, Kernel>());
        }
}

template <int Dim>
void all_kernels(int grid) {
    rows<Dim, kernels::CubicSpline<Dim>>(grid);
    rows<Dim, kernels::WendlandC2<Dim>>(grid);
    rows<Dim, kernels::WendlandC4<Dim>>(grid);
    rows<Dim, kernels::WendlandC6<Dim>>(grid);
}

}  // namespace

int main() {
    std::printf("dim,lattice,kernel,h_factor,h2_lambda_max,continuum\n");
    all_kernels<2>(64);
    all_kernels<3>(16);
}
