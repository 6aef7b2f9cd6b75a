#include "dem/contact/pair.hpp"

#include "dem/contact/damping.hpp"

namespace adem::contact {

namespace {

void fill_material(PairConstants& pc, const Material& m) {
  const double s = m.poisson_ratio;
  pc.E = m.youngs_modulus / (2.0 * (1.0 - s * s));
  const double G_p = m.youngs_modulus / (2.0 * (1.0 + s));
  pc.G = G_p / (2.0 * (2.0 - s));
  pc.omega = m.work_of_adhesion;
  if (pc.omega > 0.0) {
    const jkr::Scales js = jkr::scales(pc.R, pc.E, pc.omega);
    pc.F_C = js.F_C;
    pc.a0 = js.a0;
    pc.delta_C = js.delta_C;
  }
  pc.alpha = damping::alpha(m.restitution);
  pc.rolling_damping = m.rolling_damping;
  pc.rolling_friction = m.rolling_friction;
  pc.twisting_damping = m.twisting_damping;
  pc.friction = m.friction;
  pc.xi_crit = m.critical_rolling_length > 0.0 ? m.critical_rolling_length : m.critical_rolling_angle * pc.R;
  pc.twisting_limit_factor = m.twisting_limit_factor;
}

}  // namespace

PairConstants make_pair(const Material& m, const Sphere& i, const Sphere& j) {
  PairConstants pc;
  pc.r_i = i.radius;
  pc.r_j = j.radius;
  pc.R = i.radius * j.radius / (i.radius + j.radius);
  pc.m_eff = i.mass() * j.mass() / (i.mass() + j.mass());
  const double Ii = i.moment_of_inertia(), Ij = j.moment_of_inertia();
  pc.I_eff = Ii * Ij / (Ii + Ij);
  pc.inv_m_i = 1.0 / i.mass();
  pc.inv_m_j = 1.0 / j.mass();
  pc.inv_I_i = 1.0 / Ii;
  pc.inv_I_j = 1.0 / Ij;
  fill_material(pc, m);
  return pc;
}

PairConstants make_plane_pair(const Material& m, const Sphere& i) {
  PairConstants pc;
  pc.r_i = i.radius;
  pc.r_j = std::numeric_limits<double>::infinity();
  pc.plane = true;
  pc.R = i.radius;
  pc.m_eff = i.mass();
  pc.I_eff = i.moment_of_inertia();
  pc.inv_m_i = 1.0 / i.mass();
  pc.inv_I_i = 1.0 / i.moment_of_inertia();
  fill_material(pc, m);
  return pc;
}

}  // namespace adem::contact
