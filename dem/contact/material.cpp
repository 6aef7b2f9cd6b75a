#include "dem/contact/material.hpp"

#include "dem/common/check.hpp"

namespace adem::contact {

NormalModel parse_normal_model(const std::string& key, const std::string& name) {
  if (name == "jkr") return NormalModel::jkr;
  if (name == "hertz") return NormalModel::hertz;
  throw InputError(key, "must be one of jkr, hertz, got '" + name + "'");
}

const char* to_string(NormalModel m) { return m == NormalModel::jkr ? "jkr" : "hertz"; }

NormalModel effective_model(NormalModel requested, const Material& m) {
  return m.work_of_adhesion > 0.0 ? requested : NormalModel::hertz;
}

void validate(const Material& m) {
  for (const MaterialField& f : material_fields) {
    const std::string key = std::string("material.") + f.name;
    const double v = m.*f.member;
    switch (f.range) {
      case MaterialField::Range::positive: check::positive(key, v, f.unit); break;
      case MaterialField::Range::non_negative: check::non_negative(key, v, f.unit); break;
      case MaterialField::Range::unit_interval: check::in_range(key, v, 0.0, 1.0); break;
      // σ < 0.5 keeps the effective moduli finite and positive; auxetic materials (σ < 0) are allowed.
      case MaterialField::Range::poisson: check::in_range(key, v, -1.0, 0.5, true, true); break;
      case MaterialField::Range::angle: check::in_range(key, v, 0.0, 1.0, true, false); break;
    }
  }
}

void validate(const Sphere& s) {
  check::positive("particle.radius", s.radius, "m");
  check::positive("particle.density", s.density, "kg/m^3");
}

}  // namespace adem::contact
