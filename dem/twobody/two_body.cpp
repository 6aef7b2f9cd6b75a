#include "dem/twobody/two_body.hpp"

namespace adem::twobody {

using contact::ContactForces;

Body make_body(const contact::Sphere& s, const Vec3& x, const Vec3& v) {
  Body b;
  b.x = x;
  b.v = v;
  b.radius = s.radius;
  b.mass = s.mass();
  b.inertia = s.moment_of_inertia();
  return b;
}

TwoBody::TwoBody(contact::AnyContactLaw law, const contact::PairConstants& pc, Body i, Body j)
    : law_(law), pc_(pc), b_{i, j}, plane_(false) {
  refresh();
}

TwoBody::TwoBody(contact::AnyContactLaw law, const contact::PairConstants& pc, Body i)
    : law_(law), pc_(pc), b_{i, Body{}}, plane_(true) {
  b_[1].fixed = true;
  refresh();
}

contact::Kinematics TwoBody::kinematics() const {
  const Body& i = b_[0];
  if (plane_) return contact::sphere_plane(i.x.z(), Vec3::UnitZ(), i.v, i.w, i.radius);
  const Body& j = b_[1];
  const Vec3 d = j.x - i.x;
  return contact::sphere_sphere(d, d.norm(), i.v, j.v, i.w, j.w, i.radius, j.radius);
}

// half_dt_ahead > 0: the normal dashpot gets the rate after the coming half kick, predicted with the current
// forces cf_ (and the external ones) over that half step.
void TwoBody::evaluate(double dt, double half_dt_ahead) {
  contact::Kinematics k = kinematics();
  if (half_dt_ahead > 0.0) {
    auto kick = [&](const Body& b, const Vec3& f) -> Vec3 {
      if (b.fixed || b.lock_translation) return Vec3::Zero();
      return (f + b.force_ext) * (half_dt_ahead / b.mass);
    };
    contact::add_predicted_rate(k, kick(b_[0], cf_.force_i), plane_ ? Vec3::Zero() : kick(b_[1], -cf_.force_i));
  }
  cf_ = std::visit([&](const auto& law) { return law.evaluate(pc_, k, hist_, dt); }, law_);
}

// dt = 0 leaves the springs as they are; only the contact state (made/broken) can change.
void TwoBody::refresh() { evaluate(0.0); }

namespace {

void half_kick(Body& b, const Vec3& f, const Vec3& tq, double half_dt) {
  if (b.fixed) return;
  if (!b.lock_translation) b.v += (f + b.force_ext) * (half_dt / b.mass);
  if (!b.lock_rotation) b.w += (tq + b.torque_ext) * (half_dt / b.inertia);
}

}  // namespace

void TwoBody::step(double dt) {
  const double h = 0.5 * dt;
  half_kick(b_[0], cf_.force_i, cf_.torque_i, h);
  if (!plane_) half_kick(b_[1], -cf_.force_i, cf_.torque_j, h);
  // A fixed body is not kicked but drifts with its prescribed velocity (kinematic driving).
  for (Body& b : b_)
    if (!b.lock_translation) b.x += b.v * dt;
  evaluate(dt, h);
  half_kick(b_[0], cf_.force_i, cf_.torque_i, h);
  if (!plane_) half_kick(b_[1], -cf_.force_i, cf_.torque_j, h);
  t_ += dt;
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
  if (!hist_.in_contact) return 0.0;
  const double delta = kinematics().delta;
  return std::visit([&](const auto& law) { return decltype(law.normal)::energy(pc_, delta); }, law_);
}

}  // namespace adem::twobody
