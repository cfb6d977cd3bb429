// Eos base: default valid range, range errors, and the safeguarded Newton inversion ρ(P, T) (docs/eos.md §1).
#include "disph/eos/eos.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <utility>

namespace disph::eos {

namespace {

constexpr double rho_rel_tolerance = 1e-12;
constexpr int max_iterations = 200;
constexpr int bracket_scan_points = 64;
constexpr int plain_newton_iterations = 8;
constexpr double T_rel_tolerance = 1e-12;
constexpr double T_bracket_start = 1000.0;  // [K]; the upper end doubles from here until u(T) passes u
constexpr double T_search_max = 1e9;        // [K]; no bracket is sought beyond

std::string describe_range(const ValidRange& r) {
    std::ostringstream os;
    os.precision(6);
    os << "rho in [" << r.rho_min << ", " << r.rho_max << "] kg/m^3, T in [" << r.T_min << ", " << r.T_max << "] K";
    return os.str();
}

}  // namespace

ValidRange Eos::valid_range() const {
    const double rho0 = reference_density();
    return {0.5 * rho0, 3.0 * rho0, 0.0, std::numeric_limits<double>::max()};
}

namespace {

// "<name>: <what> (<the valid range>)" as a RangeError, the numbers of `what` to 8 digits.
template <class Write>
[[noreturn]] void throw_range_error(const Eos& eos, Write what) {
    std::ostringstream os;
    os.precision(8);
    os << eos.name() << ": ";
    what(os);
    os << " (" << describe_range(eos.valid_range()) << ")";
    throw RangeError(os.str());
}

}  // namespace

void Eos::throw_out_of_range(double rho, double T) const {
    throw_range_error(*this, [&](std::ostream& os) {
        os << "state rho = " << rho << " kg/m^3, T = " << T << " K is outside the valid range";
    });
}

void Eos::throw_no_density(double P, double T) const {
    throw_range_error(*this, [&](std::ostream& os) {
        os << "no density gives P = " << P << " Pa at T = " << T << " K within the valid range";
    });
}

void Eos::throw_no_temperature(double rho, double u) const {
    throw_range_error(*this, [&](std::ostream& os) {
        os << "no temperature gives u = " << u << " J/kg at rho = " << rho << " kg/m^3 within the valid range";
    });
}

double Eos::temperature_from_rho_u(double rho, double u) const {
    const ValidRange r = valid_range();
    if (!(rho >= r.rho_min && rho <= r.rho_max) || !std::isfinite(u)) throw_no_temperature(rho, u);
    double lo = r.T_min;
    const double u_lo = internal_energy(rho, lo);
    if (u == u_lo) return lo;
    if (u < u_lo) throw_no_temperature(rho, u);
    const double T_cap = std::min(r.T_max, T_search_max);
    double hi = std::min(std::max(2.0 * lo, T_bracket_start), T_cap);
    while (internal_energy(rho, hi) < u) {
        if (hi >= T_cap) throw_no_temperature(rho, u);
        lo = hi;
        hi = std::min(2.0 * hi, T_cap);
    }
    for (int it = 0; it < max_iterations && hi - lo > T_rel_tolerance * hi; ++it) {
        const double mid = 0.5 * (lo + hi);
        (internal_energy(rho, mid) < u ? lo : hi) = mid;
    }
    return 0.5 * (lo + hi);
}

// Plain Newton from the guess first (a solver passing the previous density converges in two or three evaluations).
// If it stalls or leaves the range: Newton on f(ρ) = P(ρ,T) − P with f' = P_rho, kept inside a sign-changing
// bracket [lo, hi] and replaced by bisection whenever the step would leave it or would not halve it (rtsafe). If the
// ends of the valid range do not bracket a root, P(ρ) is not monotonic there: the sign change of a coarse grid
// nearest the guess is used.
double Eos::rho_from_PT(double P, double T, double rho_guess) const {
    const ValidRange r = valid_range();
    if (!(T >= r.T_min && T <= r.T_max) || !std::isfinite(P)) throw_no_density(P, T);
    const auto f = [&](double rho) { return eval(rho, T).P - P; };
    double rho = std::clamp(rho_guess > 0 ? rho_guess : reference_density(), r.rho_min, r.rho_max);

    double x = rho;
    for (int it = 0; it < plain_newton_iterations; ++it) {
        const State s = eval(x, T);
        if (s.P == P) return x;
        if (!(s.P_rho > 0)) break;
        const double dx = (s.P - P) / s.P_rho;
        x -= dx;
        if (!(x >= r.rho_min && x <= r.rho_max)) break;
        if (std::abs(dx) <= rho_rel_tolerance * x) return x;
    }

    double lo = r.rho_min, hi = r.rho_max, f_lo = f(lo), f_hi = f(hi);
    if ((f_lo > 0) == (f_hi > 0) && f_lo != 0 && f_hi != 0) {
        bool found = false;
        double a = lo, f_a = f_lo;
        const double step = (r.rho_max - r.rho_min) / bracket_scan_points;
        for (int i = 1; i <= bracket_scan_points; ++i) {
            const double b = i == bracket_scan_points ? r.rho_max : r.rho_min + i * step;
            const double f_b = f(b);
            const bool nearer = !found || std::abs(0.5 * (a + b) - rho) < std::abs(0.5 * (lo + hi) - rho);
            if ((f_a > 0) != (f_b > 0) && nearer) {
                lo = a, hi = b, f_lo = f_a, f_hi = f_b;
                found = true;
            }
            a = b, f_a = f_b;
        }
        if (!found) throw_no_density(P, T);
    }
    if (f_lo == 0) return lo;
    if (f_hi == 0) return hi;
    if (f_lo > 0) std::swap(lo, hi);  // now f(lo) < 0 < f(hi)
    rho = std::clamp(rho, std::min(lo, hi), std::max(lo, hi));

    double dx_old = std::abs(hi - lo), dx = dx_old;
    State s = eval(rho, T);
    double f_rho = s.P - P;
    for (int it = 0; it < max_iterations; ++it) {
        if (f_rho == 0) return rho;
        const double df = s.P_rho;
        const bool newton_leaves_bracket = ((rho - hi) * df - f_rho) * ((rho - lo) * df - f_rho) > 0;
        const bool newton_too_slow = std::abs(2 * f_rho) > std::abs(dx_old * df);
        dx_old = dx;
        if (newton_leaves_bracket || newton_too_slow) {
            dx = 0.5 * (hi - lo);
            rho = lo + dx;
        } else {
            dx = f_rho / df;
            rho -= dx;
        }
        if (std::abs(dx) <= rho_rel_tolerance * rho) return rho;
        s = eval(rho, T);
        f_rho = s.P - P;
        (f_rho < 0 ? lo : hi) = rho;
    }
    throw_no_density(P, T);
}

}  // namespace disph::eos
