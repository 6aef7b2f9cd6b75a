#pragma once
// The contact composite: one function fixes the order of the sub-models and passes what a later stage needs
// (the contact radius, F_ne and hence F_crit) forward as values.
//
//   1. normal elastic(-adhesive) force and contact existence       (normal.hpp: JKR or Hertz)
//   2. normal dashpot  F_nd = η_N·dδ/dt, η_N = α(e)·sqrt(2m*·K_N)   (damping.hpp)
//   3. F_crit = μ_f·|F_ne + 2F_C|                                   (sliding.hpp)
//   4. sliding spring-dashpot, limited by F_crit                    (sliding.hpp)
//   5. rolling resistance, limited by ξ_crit                        (rolling.hpp)
//   6. twisting resistance, limited by c·a·F_crit                   (twisting.hpp)
//   7. assembly: force on i  F_i = -(F_ne + F_nd)·n + F_s;  j receives -F_i;
//                torque on i T_i = l_i·n × F_s + M_r + M_t·n;
//                torque on j T_j = l_j·n × F_s - M_r - M_t·n.
// Forces and torques conserve linear and angular momentum (tests/contact/test_model.cpp).
//
// The normal model is a template parameter; the run picks one alternative of AnyContactLaw once and visits it
// outside the pair loop.
#include <algorithm>
#include <type_traits>
#include <variant>

#include "dem/contact/damping.hpp"
#include "dem/contact/history.hpp"
#include "dem/contact/kinematics.hpp"
#include "dem/contact/normal.hpp"
#include "dem/contact/rolling.hpp"
#include "dem/contact/sliding.hpp"
#include "dem/contact/twisting.hpp"

namespace adem::contact {

struct ContactForces {
  bool in_contact = false;
  bool made = false;             // the contact was made in this evaluation
  bool broken = false;           // the contact broke in this evaluation
  Vec3 force_i = Vec3::Zero();   // total contact force on i [N]
  Vec3 torque_i = Vec3::Zero();  // [N·m]
  Vec3 torque_j = Vec3::Zero();  // [N·m]
  double normal_force = 0.0;     // F_n = F_ne + F_nd [N], positive = repulsive
  double elastic_normal_force = 0.0;  // F_ne [N]
  double contact_radius = 0.0;   // a [m]
  double critical_force = 0.0;   // F_crit [N]
  Vec3 tangential_force = Vec3::Zero();  // F_s on i [N]
  Vec3 rolling_torque = Vec3::Zero();    // M_r on i [N·m]
  double twisting_moment = 0.0;          // M_t on i [N·m]
  bool sliding = false, rolling_plastic = false, twisting_slip = false;
  // Energy bookkeeping (docs/deposition.md, "Energy budget"): the dissipative parts of the forces above, whose
  // work the integrator realises (positive F_nd = repulsive, like F_n).
  double normal_damping_force = 0.0;           // F_nd = η_N·dδ/dt [N]; on i: -F_nd·n
  Vec3 sliding_damping_force = Vec3::Zero();   // -η_T·v_slip on i [N] (0 while slipping: the spring carries F_s)
  Vec3 rolling_damping_torque = Vec3::Zero();  // n × η_R·v_L on i [N·m] (0 while plastic)
  double twisting_damping_moment = 0.0;        // -η_Q·Ω_T on i about n [N·m] (0 while slipping)
};


// Energy held by a contact [J], by sub-model: the JKR (or Hertz) elastic + surface energy U(δ) relative to the
// moment the contact was made (F_ne = dU/dδ, jkr.hpp), and the springs ½k_T|ξ_s|², (k_r/2R)|ξ_r|², ½k_Q φ_t².
// The rolling spring's energy follows from the work of M_r on the relative rotation: M_r·Ω_rel = -(k_r/R)ξ_r·v_L.
struct ContactEnergy {
  double normal = 0.0, sliding = 0.0, rolling = 0.0, twisting = 0.0;
  double total() const { return normal + sliding + rolling + twisting; }
};

// Energy a contact's springs lost in one evaluation [J], by sub-model (spring_losses below).
struct SpringLosses {
  ContactEnergy stiffening;  // -½Δk·ξ0·ξ1: lost (< 0: gained) as the stiffness follows the contact radius
  ContactEnergy limit;       // Coulomb slip, plastic rolling, twisting slip
};

template <class Normal>
struct ContactLaw {
  Normal normal{};

  static constexpr const char* name() { return Normal::name; }
  static double range(const PairConstants& pc) { return Normal::range(pc); }

  ContactForces evaluate(const PairConstants& pc, const Kinematics& k, ContactHistory& h, double dt) const {
    ContactForces out;
    const NormalResult nr = normal(pc, k.delta, h.in_contact, h.radius_root);
    if (!nr.in_contact) {
      out.broken = h.in_contact;
      h = ContactHistory{};
      return out;
    }
    out.made = !h.in_contact;
    h.in_contact = true;
    h.radius_root = nr.root;
    out.in_contact = true;
    out.contact_radius = nr.a;
    out.elastic_normal_force = nr.F_ne;

    // 2. dashpot
    const double K_N = 4.0 / 3.0 * pc.E * nr.a;
    const double eta_N = damping::normal_coefficient(pc.alpha, pc.m_eff, K_N);
    out.normal_damping_force = eta_N * k.damping_rate;  // kinematics.hpp: the end-of-step rate
    out.normal_force = nr.F_ne + out.normal_damping_force;

    // 3.–4. sliding
    out.critical_force = sliding::critical_force(pc.friction, nr.F_ne, nr.F_C);
    const double k_T = sliding::stiffness(pc.G, nr.a);
    const auto s = sliding::force(k_T, eta_N, out.critical_force, k.n, k.v_slip, h.sliding_spring, dt);
    out.tangential_force = s.force;
    out.sliding = s.slipping;
    if (!s.slipping) out.sliding_damping_force = -eta_N * k.v_slip;

    // 5. rolling
    const double k_r = rolling_stiffness(pc, nr.F_C, nr.a_over_a0, nr.F_ne);
    const double eta_R = rolling::damping_coefficient(pc.rolling_damping, pc.I_eff, k_r, pc.R);
    const auto r = rolling::torque(k_r, eta_R, pc.xi_crit, pc.R, k.n, k.omega_rel, h.rolling_spring, dt);
    out.rolling_torque = r.torque;
    out.rolling_plastic = r.plastic;
    if (!r.plastic) out.rolling_damping_torque = r.torque - k.n.cross(k_r * h.rolling_spring);  // n × η_R·v_L

    // 6. twisting
    const double k_Q = twisting_stiffness(k_T, nr.a);
    const double eta_Q = twisting::damping_coefficient(pc.twisting_damping, eta_N, nr.a, pc.I_eff, k_Q);
    const double M_crit = pc.twisting_limit_factor * nr.a * out.critical_force;
    const auto t = twisting::moment(k_Q, eta_Q, M_crit, k.n, k.omega_rel, h.twisting_angle, dt);
    out.twisting_moment = t.moment;
    out.twisting_slip = t.slipping;
    if (!t.slipping) out.twisting_damping_moment = t.moment + k_Q * h.twisting_angle;  // -η_Q·Ω_T

    // 7. assembly
    out.force_i = -out.normal_force * k.n + s.force;
    const Vec3 nxF = k.n.cross(s.force);
    const Vec3 couple = r.torque + t.moment * k.n;
    out.torque_i = k.lever_i * nxF + couple;
    out.torque_j = k.lever_j * nxF - couple;
    return out;
  }

  // k_r = 4·F_C·(a/a0)^(3/2) + μ_r·R·F_ne⁺/ξ_crit (rolling.hpp); x = a/a0.
  static double rolling_stiffness(const PairConstants& pc, double F_C, double x, double F_ne) {
    return rolling::stiffness(F_C, x) + rolling::friction_stiffness(pc.rolling_friction, pc.R, F_ne, pc.xi_crit);
  }

  // k_Q = ½·k_T·a² (twisting.hpp).
  static double twisting_stiffness(double k_T, double a) { return 0.5 * k_T * a * a; }

  // Energy held by a made contact (history h) at overlap δ [J]; δ is clamped to the range (-range, ∞) the
  // contact exists on.
  ContactEnergy stored_energy(const PairConstants& pc, double delta, const ContactHistory& h) const {
    ContactEnergy e;
    if (!h.in_contact) return e;
    const double d = std::max(delta, -range(pc));
    const NormalResult nr = normal(pc, d, true);
    const double k_T = sliding::stiffness(pc.G, nr.a);
    e.normal = Normal::energy(pc, d);
    e.sliding = 0.5 * k_T * h.sliding_spring.squaredNorm();
    e.rolling = 0.5 * rolling_stiffness(pc, nr.F_C, nr.a_over_a0, nr.F_ne) / pc.R * h.rolling_spring.squaredNorm();
    e.twisting = 0.5 * twisting_stiffness(k_T, nr.a) * h.twisting_angle * h.twisting_angle;
    return e;
  }

  // The springs' losses in one evaluation (the contact existed before it: before/after are its history before
  // and after the evaluation). For a spring with generalised force F = -k·ξ on its coordinate q (sliding: ξ_s,
  // dq = v_slip·dt; rolling: ξ_r with k_r/R, dq = v_L·dt, since M_r·Ω_rel = -(k_r/R)ξ_r·v_L; twisting: φ_t,
  // dq = Ω_T·dt) velocity Verlet realises the work Σ F_n·(q_(n+1) - q_(n-1))/2, which is, step by step, the
  // trapezoid ½(F_(n-1) + F_n)·dq_n. The energy lost in the step is that work done on the spring minus the
  // change of its energy ½k|ξ|²:
  //   D = ½(k1·ξ1 + k0·ξ0)·dq - ½(k1|ξ1|² - k0|ξ0|²)
  // (0: the previous evaluation, its stiffness at the overlap δ - δ̇·dt; ξ0 turned into the current tangent
  // plane, which keeps its length). With ξ1 = ξ0 + dq (elastic) this is exactly D = -½(k1 - k0)·ξ0·ξ1, the
  // stiffening: the incremental spring is not conservative, U changes with k at a length no force moved. When
  // the limit acts (ξ1 reset), D minus that stiffening is the slip loss. Exact to the integrator's accuracy,
  // unlike ½k(|ξ_trial|² - |ξ1|²), which lags the realised work by half a step at every onset and end of slip.
  SpringLosses spring_losses(const PairConstants& pc, const Kinematics& k, const ContactHistory& before,
                             const ContactHistory& after, const ContactForces& cf, double dt) const {
    SpringLosses out;
    const double a1 = cf.contact_radius, x1 = pc.a0 > 0.0 ? a1 / pc.a0 : 0.0;
    // The previous evaluation's contact radius at δ0 = δ - δ̇·dt. Hertz: a0 = sqrt(R·δ0) exactly. JKR: to first
    // order from dδ/dx = 6^(1/3)·δ_C·(4x - (2/3)x^(-1/2)) at this evaluation (a second closed-form inversion would
    // double the cost of the normal stage), kept on the stable branch x ≥ 6^(-2/3); the error is O(dt²).
    double a0_prev = 0.0, x0_prev = 0.0;
    if constexpr (std::is_same_v<Normal, HertzNormal>) {
      a0_prev = hertz::contact_radius(pc.R, k.delta - k.delta_rate * dt);
    } else {
      const double slope = cbrt6 * pc.delta_C * (4.0 * x1 - 2.0 / (3.0 * std::sqrt(x1)));
      x0_prev = slope > 0.0 ? std::max(x1 - k.delta_rate * dt / slope, jkr_x_break) : x1;
      a0_prev = x0_prev * pc.a0;
    }
    const double kT1 = sliding::stiffness(pc.G, a1), kT0 = sliding::stiffness(pc.G, a0_prev);
    // (the rolling-friction part at F_ne of both evaluations: the previous one's from the same x0_prev, or δ0)
    double F_ne0 = 0.0;
    if (pc.rolling_friction > 0.0) {
      if constexpr (std::is_same_v<Normal, HertzNormal>) F_ne0 = hertz::force(pc.R, pc.E, std::max(k.delta - k.delta_rate * dt, 0.0));
      else F_ne0 = pc.F_C * jkr::force_ratio(x0_prev);
    }
    const double kr1 = rolling_stiffness(pc, pc.F_C, x1, cf.elastic_normal_force) / pc.R;
    const double kr0 = rolling_stiffness(pc, pc.F_C, x0_prev, F_ne0) / pc.R;
    const double kQ1 = twisting_stiffness(kT1, a1), kQ0 = twisting_stiffness(kT0, a0_prev);
    auto split = [](double k0, double k1, const auto& q0, const auto& q1, const auto& dq, bool limited,
                    double& stiffening, double& limit) {
      auto dot = [](const auto& u, const auto& v) {
        if constexpr (std::is_same_v<std::decay_t<decltype(u)>, double>) return u * v;
        else return u.dot(v);
      };
      const double D = 0.5 * dot(k1 * q1 + k0 * q0, dq) - 0.5 * (k1 * dot(q1, q1) - k0 * dot(q0, q0));
      if (!limited) {
        stiffening = D;
        return;
      }
      stiffening = -0.5 * (k1 - k0) * dot(q0, q1);
      limit = D - stiffening;
    };
    const Vec3 s0 = rotate_into_tangent_plane(before.sliding_spring, k.n);
    const Vec3 r0 = rotate_into_tangent_plane(before.rolling_spring, k.n);
    const Vec3 v_L = -pc.R * k.omega_rel.cross(k.n);  // rolling.hpp
    split(kT0, kT1, s0, after.sliding_spring, Vec3(k.v_slip * dt), cf.sliding, out.stiffening.sliding, out.limit.sliding);
    split(kr0, kr1, r0, after.rolling_spring, Vec3(v_L * dt), cf.rolling_plastic, out.stiffening.rolling,
          out.limit.rolling);
    split(kQ0, kQ1, before.twisting_angle, after.twisting_angle, k.omega_rel.dot(k.n) * dt, cf.twisting_slip,
          out.stiffening.twisting, out.limit.twisting);
    return out;
  }

  // Make and break are discontinuities of the force. Under velocity Verlet the force of an evaluation at
  // overlap δ acts over the half steps on either side of it, so a force switched on (or off) at an evaluation
  // works from (or up to) the midpoint δ_mid = δ - δ̇·dt/2 between it and the evaluation before (δ̇ is the rate
  // the evaluation sees, from the half-step velocity). The jumps below are the stored energy there.
  //
  // Made at this evaluation (k, elastic force F_ne from evaluate): the contact starts with U(δ_mid)
  // ≈ U(δ) - F_ne·δ̇·dt/2 that no force supplied, so the energy lost is -U(δ_mid) (O(dt); the closed-form model's
  // snap-in at δ = 0 itself stores nothing).
  static double make_loss(const PairConstants& pc, const Kinematics& k, double F_ne, double dt) {
    return -(Normal::energy(pc, k.delta) - 0.5 * F_ne * k.delta_rate * dt);
  }

  // Broken at this evaluation (k beyond the range; h the history before it): the energy the contact takes with
  // it. Normal: U at the break point δ_b = -range (the hysteresis loss W = U(-δ_C) for JKR, 0 for Hertz),
  // extrapolated to δ_mid with the force there, U(δ_b) + F_ne(δ_b)·(δ_mid - δ_b). Springs: their energy at the
  // last evaluation in contact (stiffness at δ - δ̇·dt) plus the work their force did on the bodies over the
  // half step after it (spring_losses: Verlet realises F_m over dq/2 beyond the last trapezoid), e.g.
  // ½k_T·(|ξ|² + ξ·dq) with ξ = R(ξ_s), dq = v_slip·dt.
  ContactEnergy break_loss(const PairConstants& pc, const Kinematics& k, const ContactHistory& h, double dt) const {
    ContactEnergy e;
    const double d_b = -range(pc);
    const double d_mid = k.delta - 0.5 * k.delta_rate * dt;
    e.normal = Normal::energy(pc, d_b) + normal(pc, d_b, true).F_ne * (d_mid - d_b);
    const NormalResult last = normal(pc, std::max(k.delta - k.delta_rate * dt, d_b), true);
    const double k_T = sliding::stiffness(pc.G, last.a);
    const Vec3 xi_s = rotate_into_tangent_plane(h.sliding_spring, k.n), dq_s = dt * k.v_slip;
    const Vec3 xi_r = rotate_into_tangent_plane(h.rolling_spring, k.n), dq_r = -dt * pc.R * k.omega_rel.cross(k.n);
    const double phi = h.twisting_angle, dq_t = dt * k.omega_rel.dot(k.n);
    e.sliding = 0.5 * k_T * (xi_s.squaredNorm() + xi_s.dot(dq_s));
    e.rolling = 0.5 * rolling_stiffness(pc, last.F_C, last.a_over_a0, last.F_ne) / pc.R *
                (xi_r.squaredNorm() + xi_r.dot(dq_r));
    e.twisting = 0.5 * twisting_stiffness(k_T, last.a) * (phi * phi + phi * dq_t);
    return e;
  }
};

using JkrContact = ContactLaw<JkrNormal>;
using JkrClosedFormContact = ContactLaw<JkrClosedFormNormal>;
using HertzContact = ContactLaw<HertzNormal>;
using AnyContactLaw = std::variant<JkrContact, HertzContact, JkrClosedFormContact>;

// The law for a model name and material: JKR with ω = 0 runs as Hertz (contact::effective_model).
// closed_form_jkr: a(δ) in closed form at every evaluation instead of from the contact's previous root.
inline AnyContactLaw make_contact_law(NormalModel model, const Material& m, bool closed_form_jkr = false) {
  if (effective_model(model, m) == NormalModel::hertz) return HertzContact{};
  if (closed_form_jkr) return JkrClosedFormContact{};
  return JkrContact{};
}

}  // namespace adem::contact
