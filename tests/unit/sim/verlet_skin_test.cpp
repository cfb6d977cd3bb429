#include "disph/sim/verlet_skin.hpp"

#include <catch2/catch.hpp>

using namespace disph;

TEST_CASE("Verlet skin: the first build and a list that never expired take the least skin", "[sim][skin]") {
    CHECK(VerletSkin::first(0.1) == VerletSkin::min);
    CHECK(VerletSkin::next(0.0, 1000, 0.1) == VerletSkin::min);
    CHECK(VerletSkin::first(0.0) == 0.0);  // a skin of zero stays zero
    CHECK(VerletSkin::next(0.5, 1, 0.0) == 0.0);
}

TEST_CASE("Verlet skin: the next list lasts the target steps at the measured rate, up to the largest skin", "[sim][skin]") {
    const double rate = 0.001;  // of the support per step
    CHECK(VerletSkin::next(rate * 30, 30, 0.1) == Approx(rate * VerletSkin::target_steps));
    CHECK(VerletSkin::next(0.03, 1, 0.1) == 0.1);  // faster than the largest skin allows
    CHECK(VerletSkin::next(0.03, 0, 0.1) == 0.1);  // a list expired in its first step counts one
}
