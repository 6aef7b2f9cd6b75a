#pragma once
// Material and surface parameters (SI), validated once at the boundary.
//
// The paper (Liu, Li & Chen) gives ρ_p, r_p, ω, U0, μ_f and θ_crit; Young's modulus, Poisson's ratio and the
// restitution coefficient are not stated, and the defaults below are assumptions (see docs/physics.md).
#include <array>
#include <string>

#include "dem/contact/constants.hpp"

namespace adem::contact {

// Normal contact model, chosen once per run outside the pair loop.
enum class NormalModel { jkr, hertz };

NormalModel parse_normal_model(const std::string& key, const std::string& name);
const char* to_string(NormalModel m);

struct Material;
// The model a contact actually runs: JKR needs adhesion, and JKR with ω = 0 is exactly Hertz (its scales vanish).
// The one place that decides whether a pair is adhesive.
NormalModel effective_model(NormalModel requested, const Material& m);
inline bool adhesive(NormalModel requested, const Material& m) { return effective_model(requested, m) == NormalModel::jkr; }

// Bulk and surface properties shared by the particles and the substrate (same material; docs/physics.md, "Parameters").
struct Material {
  double youngs_modulus = 1.0e8;            // E [Pa]                     (assumed)
  double poisson_ratio = 0.33;              // σ [-]                      (assumed)
  double restitution = 0.5;                 // e [-], non-adhesive normal restitution (assumed)
  double work_of_adhesion = 0.030;          // ω [J/m²] = 2γ (twice the surface energy)
  double friction = 0.3;                    // μ_f [-]
  double critical_rolling_angle = 0.01;     // θ_crit [-], ξ_crit = θ_crit·R
  double critical_rolling_length = 0.0;     // ξ_crit [m]; when > 0 it replaces θ_crit·R
  double twisting_limit_factor = paper_twisting_limit_factor;  // c in M_t,crit = c·a·F_crit
  double rolling_damping = 1.0;             // damping ratio ζ_R of the rolling dashpot (0 = none), docs/physics.md
  double twisting_damping = 1.0;            // damping-ratio floor ζ_Q of the twisting dashpot (0 = Marshall's ½η_T a²)
  double rolling_friction = 0.0;            // μ_r [-]: load-proportional rolling resistance (0 = the paper's law alone)
};

// The material's fields, in one list: each one's name (the scene key material.<name>, the contact option
// --<name with dashes>, the JSON key), its member, a one-line help and the range validate() enforces.
struct MaterialField {
  enum class Range { positive, non_negative, unit_interval, poisson, angle };
  const char* name;
  double Material::*member;
  Range range;
  const char* unit;  // in the range's error message ("" = dimensionless)
  const char* help;
};
inline constexpr std::array<MaterialField, 11> material_fields{{
    {"youngs_modulus", &Material::youngs_modulus, MaterialField::Range::positive, "Pa",
     "Young's modulus E [Pa] (assumed default 1e8)"},
    {"poisson_ratio", &Material::poisson_ratio, MaterialField::Range::poisson, "", "Poisson ratio (assumed default 0.33)"},
    {"restitution", &Material::restitution, MaterialField::Range::unit_interval, "",
     "normal restitution e in [0, 1] (assumed default 0.5)"},
    {"work_of_adhesion", &Material::work_of_adhesion, MaterialField::Range::non_negative, "J/m^2",
     "work of adhesion w = 2 gamma [J/m^2]"},
    {"friction", &Material::friction, MaterialField::Range::non_negative, "", "sliding friction coefficient mu_f"},
    {"critical_rolling_angle", &Material::critical_rolling_angle, MaterialField::Range::angle, "",
     "theta_crit, xi_crit = theta_crit R"},
    {"critical_rolling_length", &Material::critical_rolling_length, MaterialField::Range::non_negative, "m",
     "fixed xi_crit [m]; 0 = use the angle"},
    {"twisting_limit_factor", &Material::twisting_limit_factor, MaterialField::Range::non_negative, "",
     "c in M_t,crit = c a F_crit (paper 3pi/16)"},
    {"rolling_damping", &Material::rolling_damping, MaterialField::Range::non_negative, "",
     "damping ratio of the rolling dashpot (0 = none, 1 = critical)"},
    {"twisting_damping", &Material::twisting_damping, MaterialField::Range::non_negative, "",
     "damping-ratio floor of the twisting dashpot (0 = Marshall)"},
    {"rolling_friction", &Material::rolling_friction, MaterialField::Range::non_negative, "",
     "mu_r: rolling yield torque + mu_r R F_ne (0 = the paper's law; a non-adhesive deposition needs > 0)"},
}};

// Throws InputError naming "material.<field>" and the allowed range.
void validate(const Material& m);

// A sphere: radius [m] and density [kg/m³].
struct Sphere {
  double radius = 1.0e-6;
  double density = 2500.0;
  double mass() const { return 4.0 / 3.0 * pi * radius * radius * radius * density; }
  double moment_of_inertia() const { return 0.4 * mass() * radius * radius; }  // I = (2/5) m r²
};

// Throws InputError naming "particle.radius" / "particle.density".
void validate(const Sphere& s);

}  // namespace adem::contact
