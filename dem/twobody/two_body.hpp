#pragma once
// Two bodies — two spheres, or a sphere and the fixed plane z = 0 — integrated with velocity Verlet through the
// same contact composite as the deposition engine. The test bed of the contact laws: collisions, pull-off,
// threshold and equilibrium checks (dem/twobody/experiments.hpp, validation/).
//
// Step (velocity Verlet, forces evaluated with the half-step velocities as in LAMMPS's nve/sphere, except the
// normal dashpot, which sees the end-of-step rate predicted with the last forces: contact/kinematics.hpp):
//   v ← v + (F/m)·dt/2,  Ω ← Ω + (T/I)·dt/2,  x ← x + v·dt,  F, T ← contact(x, v, Ω; v + (F/m)·dt/2) + external,
//   v ← v + (F/m)·dt/2,  Ω ← Ω + (T/I)·dt/2.
// A body can be fixed (no forces act on it; it drifts with its own, prescribed velocity: kinematic driving),
// or have its translation or rotation locked.
#include "dem/common/vec3.hpp"
#include "dem/contact/model.hpp"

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
  bool lock_translation = false;
  bool lock_rotation = false;
};

Body make_body(const contact::Sphere& s, const Vec3& x, const Vec3& v = Vec3::Zero());

class TwoBody {
 public:
  // Sphere–sphere: pc from contact::make_pair.
  TwoBody(contact::AnyContactLaw law, const contact::PairConstants& pc, Body i, Body j);
  // Sphere–plane (plane z = 0, outward normal +z): pc from contact::make_plane_pair.
  TwoBody(contact::AnyContactLaw law, const contact::PairConstants& pc, Body i);

  void step(double dt);

  Body& body_i() { return b_[0]; }
  Body& body_j() { return b_[1]; }
  const Body& body_i() const { return b_[0]; }
  const Body& body_j() const { return b_[1]; }
  bool plane() const { return plane_; }
  double time() const { return t_; }
  const contact::ContactForces& contact() const { return cf_; }
  const contact::ContactHistory& history() const { return hist_; }
  const contact::PairConstants& pair() const { return pc_; }

  // Current kinematics of the pair (n, δ, rates).
  contact::Kinematics kinematics() const;
  // Re-evaluate the contact at the current state without advancing springs (dt = 0).
  void refresh();

  double kinetic_energy() const;
  // Elastic + adhesive energy stored in the normal contact, relative to its making (0 when apart).
  double stored_normal_energy() const;

 private:
  void evaluate(double dt, double half_dt_ahead = 0.0);

  contact::AnyContactLaw law_;
  contact::PairConstants pc_;
  Body b_[2];
  bool plane_ = false;
  contact::ContactHistory hist_;
  contact::ContactForces cf_;
  double t_ = 0.0;
};

}  // namespace adem::twobody
