#include "dem/twobody/two_body.hpp"

#include <limits>

#include "dem/core/integrator.hpp"

namespace adem::twobody {

using contact::ContactForces;
using core::State;

namespace {

constexpr double inf = std::numeric_limits<double>::infinity();

}  // namespace

Body make_body(const contact::Sphere& s, const Vec3& x, const Vec3& v) {
  Body b;
  b.x = x;
  b.v = v;
  b.radius = s.radius;
  b.mass = s.mass();
  b.inertia = s.moment_of_inertia();
  return b;
}

TwoBody::TwoBody(contact::AnyContactLaw law, const contact::PairConstants& pc, Body i, Body j, bool partner_first)
    : law_(law), pc_(pc), b_{i, j}, plane_(false), partner_first_(partner_first),
      pass_(law, pc, std::nullopt, 0.0, inf, 2) {
  p_.resize(2);
  loads_.force.assign(2, Vec3::Zero());
  loads_.torque.assign(2, Vec3::Zero());
  refresh();
}

TwoBody::TwoBody(contact::AnyContactLaw law, const contact::PairConstants& pc, Body i)
    : law_(law), pc_(pc), b_{i, Body{}}, plane_(true), pass_(law, pc, pc, 0.0, inf, 1) {
  b_[1].fixed = true;
  p_.resize(1);
  loads_.force.assign(1, Vec3::Zero());
  loads_.torque.assign(1, Vec3::Zero());
  refresh();
}

// The store holds the bodies at the slots of slot(); a fixed body is not kicked (1/m = 1/I = 0), a fixed body at
// rest is a sleeper, a locked rotation has 1/I = 0. The forces of the last pass are recomposed with the current
// external loads, so that a load changed between steps acts from the start of the step.
void TwoBody::load() {
  active_.clear();
  for (int k = 0; k < (plane_ ? 1 : 2); ++k) {
    const Body& b = b_[k];
    const std::uint32_t s = slot(k);
    p_.x[s] = b.x;
    p_.v[s] = b.v;
    p_.w[s] = b.w;
    p_.radius[s] = b.radius;
    p_.mass[s] = b.mass;
    p_.inv_mass[s] = b.fixed ? 0.0 : 1.0 / b.mass;
    p_.inv_inertia[s] = b.fixed || b.lock_rotation ? 0.0 : 1.0 / b.inertia;
    const bool asleep = b.fixed && b.v == Vec3::Zero() && b.w == Vec3::Zero();
    p_.state[s] = asleep ? State::sleeping : State::active;
    if (!asleep) active_.push_back(s);
    const Vec3 f_contact = k == 0 ? cf_.force_i : Vec3(-cf_.force_i);
    const Vec3 t_contact = k == 0 ? cf_.torque_i : cf_.torque_j;
    loads_.force[s] = b.fixed ? Vec3::Zero() : b.force_ext;
    loads_.torque[s] = b.fixed ? Vec3::Zero() : b.torque_ext;
    p_.f[s] = f_contact + loads_.force[s];
    p_.t[s] = t_contact + loads_.torque[s];
  }
  pass_.build_all(p_, active_);
}

void TwoBody::unload() {
  for (int k = 0; k < (plane_ ? 1 : 2); ++k) {
    const std::uint32_t s = slot(k);
    b_[k].x = p_.x[s];
    b_[k].v = p_.v[s];
    b_[k].w = p_.w[s];
  }
}

contact::Kinematics TwoBody::kinematics() const {
  const Body& i = b_[0];
  if (plane_) return contact::sphere_plane(i.x.z(), Vec3::UnitZ(), i.v, i.w, i.radius);
  const Body& j = b_[1];
  const Vec3 d = j.x - i.x;
  return contact::sphere_sphere(d, d.norm(), i.v, j.v, i.w, j.w, i.radius, j.radius);
}

contact::ContactHistory TwoBody::history() const {
  if (plane_) return pass_.table().floor[0].history;
  auto it = pass_.table().pairs.find(core::pair_key(0, 1));
  if (it == pass_.table().pairs.end()) return {};
  return partner_first_ ? contact::seen_from_other_side(it->second.history) : it->second.history;
}

// One force pass; cf_ is the contact as it acts on body i (the pass reports it from the side it was listed from).
void TwoBody::evaluate(double dt) {
  pass_.evaluate(p_, active_, core::PeriodicBox::open(), {dt, Vec3::Zero(), inf, t_, steps_}, ledger_, &loads_,
                 &probe_);
  cf_ = ContactForces{};
  for (const auto& e : probe_.entries) {
    cf_ = e.forces;
    if (e.i != slot(0)) {  // evaluated from j's side: the force on i is the reaction, the torques swap
      cf_.force_i = -e.forces.force_i;
      cf_.tangential_force = -e.forces.tangential_force;
      cf_.rolling_torque = -e.forces.rolling_torque;
      cf_.twisting_moment = -e.forces.twisting_moment;
      cf_.torque_i = e.forces.torque_j;
      cf_.torque_j = e.forces.torque_i;
      cf_.sliding_damping_force = -e.forces.sliding_damping_force;
      cf_.rolling_damping_torque = -e.forces.rolling_damping_torque;
      cf_.twisting_damping_moment = -e.forces.twisting_damping_moment;
    }
  }
}

// dt = 0 leaves the springs as they are; only the contact state (made/broken) can change.
void TwoBody::refresh() {
  load();
  evaluate(0.0);
  unload();
}

void TwoBody::step(double dt) {
  load();
  const double h = 0.5 * dt;
  for (std::uint32_t s : active_) {
    core::half_kick(p_, s, h, ledger_);
    core::drift(p_, s, dt, core::PeriodicBox::open());
  }
  evaluate(dt);
  for (std::uint32_t s : active_) core::half_kick(p_, s, h, ledger_);
  t_ += dt;
  ++steps_;
  unload();
}

double TwoBody::kinetic_energy() const {
  double e = 0.0;
  for (int k = 0; k < (plane_ ? 1 : 2); ++k) {
    const Body& b = b_[k];
    e += 0.5 * b.mass * b.v.squaredNorm() + 0.5 * b.inertia * b.w.squaredNorm();
  }
  return e;
}

double TwoBody::stored_normal_energy() const {
  if (!history().in_contact) return 0.0;
  const double delta = kinematics().delta;
  return std::visit([&](const auto& law) { return decltype(law.normal)::energy(pc_, delta); }, law_);
}

}  // namespace adem::twobody
