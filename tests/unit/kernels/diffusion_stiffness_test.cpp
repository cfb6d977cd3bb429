// The kernel stiffness constants of the diffusion time steps (kernels/diffusion_stiffness.hpp) against the
// spectral radii of the normalised Brookshaw Laplacian on lattices and against the continuum integral.
#include "disph/kernels/diffusion_stiffness.hpp"

#include "support/lattice_stiffness.hpp"

#include <catch2/catch.hpp>

#include <algorithm>

using namespace disph;
using kernels::KernelType;
using stiffness::LatticeKind;

namespace {

constexpr KernelType all_kernels[] = {KernelType::cubic_spline, KernelType::wendland_c2, KernelType::wendland_c4,
                                      KernelType::wendland_c6};

// The largest h² λ_max over the square/cubic and triangular/hcp lattices at h_factor 1.0, 1.1, …, 2.0.
template <int Dim>
double largest_lattice_radius(KernelType type) {
    return kernels::with_kernel<Dim>(type, [](auto kernel) {
        using K = decltype(kernel);
        double worst = 0.0;
        for (const LatticeKind lattice : {LatticeKind::cubic, LatticeKind::hexagonal})
            for (int tenth = 10; tenth <= 20; ++tenth)
                worst = std::max(worst, stiffness::spectral_radius<Dim, K>(lattice, tenth / 10.0, Dim == 2 ? 48 : 12));
        return worst;
    });
}

template <int Dim>
void check_against_lattices() {
    for (const KernelType type : all_kernels) {
        const double sigma = kernels::diffusion_stiffness(type, Dim);
        const double measured = largest_lattice_radius<Dim>(type);
        INFO("dimension " << Dim << ", kernel " << static_cast<int>(type) << ": sigma " << sigma << ", lattice max "
                          << measured);
        // An upper bound, so that no kernel gets a smaller margin than Wendland C2 …
        CHECK(measured <= sigma);
        // … and a tight one (3 %: C2 in 2-D, 6.81 against 7, is the loosest), so that the margins agree.
        CHECK(measured >= 0.97 * sigma);
    }
}

// σ_K against the continuum 2 h² ∫|F| dV by quadrature: equal for the Wendland kernels (their closed forms),
// above it for the cubic spline, whose lattice radii exceed the continuum value.
template <int Dim>
void check_against_continuum() {
    for (const KernelType type : all_kernels) {
        const double continuum = kernels::with_kernel<Dim>(
            type, [](auto kernel) { return stiffness::continuum_stiffness<Dim, decltype(kernel)>(); });
        const double sigma = kernels::diffusion_stiffness(type, Dim);
        INFO("dimension " << Dim << ", kernel " << static_cast<int>(type));
        if (type == KernelType::cubic_spline)
            CHECK(sigma > continuum);
        else
            CHECK(sigma == Approx(continuum).epsilon(1e-9));
    }
}

}  // namespace

TEST_CASE("diffusion stiffness bounds the lattice spectral radii of the Brookshaw Laplacian, 2-D",
          "[kernels][stiffness]") {
    check_against_lattices<2>();
}

TEST_CASE("diffusion stiffness bounds the lattice spectral radii of the Brookshaw Laplacian, 3-D",
          "[kernels][stiffness]") {
    check_against_lattices<3>();
}

TEST_CASE("diffusion stiffness of the Wendland kernels is the continuum 2 h^2 integral of |F|",
          "[kernels][stiffness]") {
    check_against_continuum<2>();
    check_against_continuum<3>();
}

TEST_CASE("the diffusion step scale leaves Wendland C2 exactly unchanged and shortens the stiffer kernels",
          "[kernels][stiffness]") {
    using namespace kernels;
    for (const int dim : {2, 3}) {
        CHECK(diffusion_step_scale(KernelType::wendland_c2, dim) == 1.0);
        CHECK(diffusion_step_scale(KernelType::wendland_c4, dim) < 1.0);
        CHECK(diffusion_step_scale(KernelType::wendland_c6, dim) < diffusion_step_scale(KernelType::wendland_c4, dim));
        CHECK(diffusion_step_scale(KernelType::cubic_spline, dim) > 1.0);
    }
}
