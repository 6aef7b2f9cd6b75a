#pragma once
// Two bodies — two spheres, or a sphere and the fixed plane z = 0 — run by the deposition engine's own force pass
// and integrator (dem/core/force_pass.hpp, dem/core/integrator.hpp): the test bed of the contact laws and of that
// production code. Collisions, pull-off, threshold and equilibrium checks (dem/twobody/experiments.hpp,
// validation/) exercise the pair loop, its contact table, the history seen from either side and the kicks that
// make the packings.
//
// Step (velocity Verlet; the normal dashpot sees the end-of-step rate predicted with the last forces:
// contact/kinematics.hpp):
//   v ← v + (F/m)·dt/2,  Ω ← Ω + (T/I)·dt/2,  x ← x + v·dt,  F, T ← force pass + external,
//   v ← v + (F/m)·dt/2,  Ω ← Ω + (T/I)·dt/2.
// A body can be fixed (no forces act on it; it drifts with its own, prescribed velocity: kinematic driving), or
// have its rotation locked. A fixed body at rest is, to the force pass, a sleeper: the pair is then evaluated
// from the other body's side, as the deposition evaluates an active particle on a sleeping one; with
// `partner_first` that sleeper has the smaller index, and the pair is listed from its larger index (the history
// seen from the other side, contact::seen_from_other_side).
#include "dem/common/vec3.hpp"
#include "dem/contact/model.hpp"
#include "dem/core/energy.hpp"
#include "dem/core/force_pass.hpp"
#include "dem/core/particles.hpp"

namespace adem::twobody {

struct Body {
  Vec3 x = Vec3::Zero();
  Vec3 v = Vec3::Zero();
  Vec3 w = Vec3::Zero();  // angular velocity Ω [rad/s]
  double radius = 0.0;
  double mass = 0.0;
  double inertia = 0.0;
  Vec3 force_ext = Vec3::Zero();   // constant external force [N]
  Vec3 torque_ext = Vec3::Zero();  // constant external torque [N·m]
  bool fixed = false;
  bool lock_rotation = false;
};

Body make_body(const contact::Sphere& s, const Vec3& x, const Vec3& v = Vec3::Zero());

class TwoBody {
 public:
  // Sphere–sphere: pc from contact::make_pair. partner_first: body j is stored first (see above).
  TwoBody(contact::AnyContactLaw law, const contact::PairConstants& pc, Body i, Body j, bool partner_first = false);
  // Sphere–plane (plane z = 0, outward normal +z): pc from contact::make_plane_pair.
  TwoBody(contact::AnyContactLaw law, const contact::PairConstants& pc, Body i);

  void step(double dt);

  // The bodies; x, v, Ω and the external loads may be changed between steps.
  Body& body_i() { return b_[0]; }
  Body& body_j() { return b_[1]; }
  const Body& body_i() const { return b_[0]; }
  const Body& body_j() const { return b_[1]; }
  bool plane() const { return plane_; }
  double time() const { return t_; }
  // The contact's forces at the last evaluation, as acting on body i (empty when it was not evaluated: apart).
  const contact::ContactForces& contact() const { return cf_; }
  contact::ContactHistory history() const;
  const contact::PairConstants& pair() const { return pc_; }

  // Current kinematics of the pair (n, δ, rates).
  contact::Kinematics kinematics() const;
  // Re-evaluate the contact at the current state without advancing springs (dt = 0).
  void refresh();

  double kinetic_energy() const;
  // Elastic + adhesive energy stored in the normal contact, relative to its making (0 when apart).
  double stored_normal_energy() const;

 private:
  std::uint32_t slot(int body) const { return static_cast<std::uint32_t>(partner_first_ ? 1 - body : body); }
  void load();    // bodies → the store (states, inverse masses, external loads; the forces of the last pass)
  void unload();  // the store → bodies (x, v, Ω)
  void evaluate(double dt);

  contact::AnyContactLaw law_;
  contact::PairConstants pc_;
  Body b_[2];
  bool plane_ = false, partner_first_ = false;
  core::ParticleStore p_;
  core::ForcePass pass_;
  core::EnergyLedger ledger_;  // off
  core::ExternalLoads loads_;
  core::ContactProbe probe_;
  std::vector<std::uint32_t> active_;
  contact::ContactForces cf_;
  double t_ = 0.0;
  std::int64_t steps_ = 0;
};

}  // namespace adem::twobody
