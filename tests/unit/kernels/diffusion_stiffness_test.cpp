#include "disph/kernels/diffusion_stiffness.hpp"

#include "support/lattice_stiffness.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <string>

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

}  // namespace

TEST_CASE("diffusion stiffness bounds the lattice spectral radii of the Brookshaw Laplacian, 2-D", "[kernels][stiffness]") {
    check_against_lattices<2>();
}

TEST_CASE("diffusion stiffness bounds the lattice spectral radii of the Brookshaw Laplacian, 3-D", "[kernels][stiffness]") {
    check_against_lattices<3>();
}

TEST_CASE("diffusion stiffness of the Wendland kernels is the continuum 2 h^2 integral of |F|", "[kernels][stiffness]") {
    using namespace kernels;
    CHECK(diffusion_stiffness(KernelType::wendland_c2, 2) == Approx(stiffness::continuum_stiffness<2, WendlandC2<2>>()).epsilon(1e-9));
    CHECK(diffusion_stiffness(KernelType::wendland_c4, 2) == Approx(stiffness::continuum_stiffness<2, WendlandC4<2>>()).epsilon(1e-9));
    CHECK(diffusion_stiffness(KernelType::wendland_c6, 2) == Approx(stiffness::continuum_stiffness<2, WendlandC6<2>>()).epsilon(1e-9));
    CHECK(diffusion_stiffness(KernelType::wendland_c2, 3) == Approx(stiffness::continuum_stiffness<3, WendlandC2<3>>()).epsilon(1e-9));
    CHECK(diffusion_stiffness(KernelType::wendland_c4, 3) == Approx(stiffness::continuum_stiffness<3, WendlandC4<3>>()).epsilon(1e-9));
    CHECK(diffusion_stiffness(KernelType::wendland_c6, 3) == Approx(stiffness::continuum_stiffness<3, WendlandC6<3>>()).epsilon(1e-9));
    // The cubic spline's lattice radii exceed its continuum value, so its constant lies above it.
    CHECK(diffusion_stiffness(KernelType::cubic_spline, 2) > stiffness::continuum_stiffness<2, CubicSpline<2>>());
    CHECK(diffusion_stiffness(KernelType::cubic_spline, 3) > stiffness::continuum_stiffness<3, CubicSpline<3>>());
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
