// Equation-of-state interface: every thermodynamic quantity the temperature-evolving solver needs (docs/eos.md §1).
#pragma once

#include <nlohmann/json_fwd.hpp>

#include <memory>
#include <stdexcept>
#include <string>

namespace disph::eos {

// All of docs/eos.md §1 at one (ρ, T), SI units, per unit mass.
struct State {
    double P = 0;         // pressure [Pa]
    double P_T = 0;       // (∂P/∂T)_ρ [Pa/K]
    double P_rho = 0;     // (∂P/∂ρ)_T [Pa m^3/kg]
    double c_V = 0;       // specific heat at constant volume [J/(kg K)]
    double cs2 = 0;       // adiabatic sound speed squared (∂P/∂ρ)_s [m^2/s^2]
    double gamma_th = 0;  // thermodynamic Grüneisen parameter P_T/(ρ c_V) [-]
    double K_T = 0;       // isothermal bulk modulus [Pa]
    double K_S = 0;       // adiabatic bulk modulus [Pa]
    double alpha = 0;     // volumetric thermal expansivity [1/K]
    double c_P = 0;       // specific heat at constant pressure [J/(kg K)]
};

// Thrown when a state lies outside the model's range; the message names the model and the state.
class RangeError : public std::runtime_error {
  public:
    using std::runtime_error::runtime_error;
};

// The (ρ, T) box in which a model is valid; bounds are inclusive.
struct ValidRange {
    double rho_min = 0, rho_max = 0;  // [kg/m^3]
    double T_min = 0, T_max = 0;      // [K]
    // False also for NaN arguments.
    bool contains(double rho, double T) const {
        return rho >= rho_min && rho <= rho_max && T >= T_min && T <= T_max;
    }
};

class Eos {
  public:
    virtual ~Eos() = default;
    virtual std::string name() const = 0;
    // Full thermodynamic state; throws RangeError outside the model's range.
    virtual State eval(double rho, double T) const = 0;
    virtual double pressure(double rho, double T) const { return eval(rho, T).P; }
    // Specific internal energy [J/kg] relative to the model's reference state.
    virtual double internal_energy(double rho, double T) const = 0;
    // Density at (P, T) by safeguarded Newton (bisection fallback); rho_guess <= 0 means "use the reference density".
    virtual double rho_from_PT(double P, double T, double rho_guess = 0) const;
    // Temperature at which internal_energy(rho, T) = u, by bisection on a bracket within valid_range() (u rises
    // with T where c_V > 0); throws RangeError when rho is outside the range or no T in it gives u.
    double temperature_from_rho_u(double rho, double u) const;
    // Reference density ρ0 [kg/m^3] (a typical density of the material).
    virtual double reference_density() const = 0;
    // Where eval() is defined, also the bracket of rho_from_PT; default ρ in [0.5 ρ0, 3 ρ0] (docs/eos.md §1 (ii)), T ≥ 0.
    virtual ValidRange valid_range() const;

  protected:
    // Throws the RangeError of eval() for a state outside valid_range(); kept out of line, off the hot path.
    [[noreturn]] void throw_out_of_range(double rho, double T) const;
    // Throws the RangeError of rho_from_PT() when no density in valid_range() gives P at T.
    [[noreturn]] void throw_no_density(double P, double T) const;
    // Throws the RangeError of temperature_from_rho_u().
    [[noreturn]] void throw_no_temperature(double rho, double u) const;
};

// Builds an EOS from a material's "eos" object of the scenario spec, e.g. {"type": "kuwayama-iron"}.
// Throws std::invalid_argument naming the offending key.
std::unique_ptr<Eos> make_eos(const nlohmann::json& spec);

}  // namespace disph::eos
