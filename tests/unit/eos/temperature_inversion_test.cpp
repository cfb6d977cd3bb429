// temperature_from_rho_u: the inverse of internal_energy(rho, T) at fixed rho, for every model, and its errors.
#include "eos_test_support.hpp"

using namespace disph::eos;
using disph::eos::test::make;

TEST_CASE("temperature from (rho, u) inverts internal_energy for every model", "[eos][inversion]") {
    struct Case {
        const char* spec;
        double rho;
    };
    const Case cases[] = {
        {R"({"type": "kuwayama-iron"})", 7000},
        {R"({"type": "silicate-liquid", "composition": "forsterite"})", 2800},
        {R"({"type": "tillotson", "material": "iron"})", 7900},
        {R"({"type": "tillotson", "material": "granite"})", 2600},
        {R"({"type": "ideal-gas", "c_V": 718})", 1.2},
        {R"({"type": "tait", "rho0": 1000, "c0": 50, "c_V": 4186})", 1001},
        {R"({"type": "stiffened-gas", "c_V": 4186})", 1000},
    };
    for (const auto& c : cases) {
        const auto eos = make(c.spec);
        for (const double T : {2000.0, 3500.0, 6000.0}) {
            if (!eos->valid_range().contains(c.rho, T)) continue;
            const double u = eos->internal_energy(c.rho, T);
            INFO(eos->name() << " at rho = " << c.rho << ", T = " << T << ", u = " << u);
            // Bisection to 1e-12 of the bracket's upper end: the round trip holds to a few 1e-12.
            CHECK(eos->temperature_from_rho_u(c.rho, u) == Approx(T).epsilon(1e-10));
        }
    }
}

TEST_CASE("temperature from (rho, u): no solution in the valid range is a RangeError naming the state", "[eos][inversion]") {
    const auto fe = make(R"({"type": "kuwayama-iron"})");
    const double u_min = fe->internal_energy(7000, fe->valid_range().T_min);
    CHECK_THROWS_AS(fe->temperature_from_rho_u(7000, u_min - 1e6), RangeError);
    CHECK_THROWS_WITH(fe->temperature_from_rho_u(7000, u_min - 1e6),
                      Catch::Contains("no temperature gives u =") && Catch::Contains("rho = 7000"));
    CHECK_THROWS_AS(fe->temperature_from_rho_u(100, 1e5), RangeError);          // rho outside the range
    CHECK_THROWS_AS(fe->temperature_from_rho_u(7000, std::nan("")), RangeError);
}
