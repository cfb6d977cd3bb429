// Kernel-summed density with mirror images behind wall faces (summed_density.hpp).
#include "disph/sim/summed_density.hpp"

#include "disph/hydro/drivers.hpp"
#include "disph/kernels/kernel.hpp"
#include "disph/neighbors/neighbor_list.hpp"
#include "disph/sim/simulation.hpp"

#include <algorithm>

namespace disph {

namespace {

// The fluid particles, then their mirror images through every non-empty set of the wall faces within the kernel
// support of the widest particle (a particle near an edge or a corner has images through each face and both).
template <int Dim>
Particles<Dim> with_wall_images(const Scenario& sc, const Box<Dim>& box, const Particles<Dim>& p) {
    Particles<Dim> out;
    const std::size_t n = p.n_fluid;
    out.resize(n);
    out.n_fluid = n;
    std::copy_n(p.x.begin(), n, out.x.begin());
    std::copy_n(p.m.begin(), n, out.m.begin());
    std::copy_n(p.h.begin(), n, out.h.begin());
    const double reach = n == 0 ? 0.0 : 2.0 * *std::max_element(p.h.begin(), p.h.begin() + static_cast<std::ptrdiff_t>(n));
    for (std::size_t i = 0; i < n; ++i) {
        std::array<double, Dim> face{};   // the coordinate of the near wall face per axis
        std::array<bool, Dim> near{};
        for (int k = 0; k < Dim; ++k) {
            const auto& b = sc.boundaries[static_cast<std::size_t>(k)];
            const double below = p.x[i][k] - box.lo[k], above = box.hi[k] - p.x[i][k];
            const bool lower = b.lower.type == SideSpec::Type::wall && below < reach;
            const bool upper = b.upper.type == SideSpec::Type::wall && above < reach;
            if (lower || upper) {
                near[k] = true;
                face[k] = lower && (!upper || below <= above) ? box.lo[k] : box.hi[k];
            }
        }
        for (unsigned set = 1; set < (1u << Dim); ++set) {
            bool usable = true;
            Vec<Dim> image = p.x[i];
            for (int k = 0; k < Dim; ++k) {
                if (!(set & (1u << k))) continue;
                usable = usable && near[k];
                image[k] = 2.0 * face[k] - image[k];
            }
            if (!usable) continue;
            out.x.push_back(image);
            out.m.push_back(p.m[i]);
            out.h.push_back(p.h[i]);
        }
    }
    out.resize(out.x.size());  // the other fields of the images
    return out;
}

}  // namespace

template <int Dim>
std::vector<double> summed_density(const Scenario& sc, const Particles<Dim>& p) {
    const Box<Dim> box = make_box<Dim>(sc);
    const Particles<Dim> all = with_wall_images(sc, box, p);
    std::vector<double> rho(all.n_fluid), div(all.n_fluid), curl(all.n_fluid), gradh(all.n_fluid);
    kernels::with_kernel<Dim>(sc.numerics.kernel, [&](auto K) {
        NeighborList<Dim> neighbors;
        neighbors.build(box, all.x, all.h, all.n_fluid, decltype(K)::support_factor);
        hydro::density_pass<Dim, decltype(K)>(all, neighbors, box, hydro::Weight::mass, false,
                                              {&rho, &div, &curl, &gradh});
    });
    return rho;
}

template std::vector<double> summed_density<2>(const Scenario&, const Particles<2>&);
template std::vector<double> summed_density<3>(const Scenario&, const Particles<3>&);

}  // namespace disph
