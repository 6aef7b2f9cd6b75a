#include "dem/core/rigid_body.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <Eigen/Eigenvalues>

namespace adem::core {

RigidFit fit_rigid_motion(const std::vector<Vec3>& x, const std::vector<Vec3>& v, const std::vector<Vec3>& w,
                          const std::vector<double>& m, const std::vector<double>& r) {
  RigidFit f;
  const std::size_t n = x.size();
  for (std::size_t k = 0; k < n; ++k) {
    f.mass += m[k];
    f.x_c += m[k] * x[k];
    f.v_c += m[k] * v[k];
  }
  f.x_c /= f.mass;
  f.v_c /= f.mass;
  f.offsets.resize(n);
  f.radii = r;
  f.masses = m;
  for (std::size_t k = 0; k < n; ++k) {
    const Vec3 b = x[k] - f.x_c;
    f.offsets[k] = b;
    const double I_s = 0.4 * m[k] * r[k] * r[k];
    // L = Σ m b × (v − v_c) + I_s ω (orbital + spin); I = Σ m (|b|² 1 − b bᵀ) + I_s 1.
    f.L += m[k] * b.cross(v[k] - f.v_c) + I_s * w[k];
    f.inertia += m[k] * (b.squaredNorm() * Mat3::Identity() - b * b.transpose()) + I_s * Mat3::Identity();
    f.kinetic_energy += 0.5 * m[k] * v[k].squaredNorm() + 0.5 * I_s * w[k].squaredNorm();
  }
  f.omega = f.inertia.ldlt().solve(f.L);
  f.rigid_kinetic_energy = 0.5 * f.mass * f.v_c.squaredNorm() + 0.5 * f.omega.dot(f.L);
  for (std::size_t k = 0; k < n; ++k) {
    const double dv = (v[k] - f.v_c - f.omega.cross(f.offsets[k])).norm();
    const double dw = r[k] * (w[k] - f.omega).norm();
    f.residual = std::max({f.residual, dv, dw});
  }
  return f;
}

RigidBody::RigidBody(const RigidFit& fit, const Vec3& x_c0, double t0, const Vec3& gravity)
    : mass_(fit.mass), t0_(t0), x0_(x_c0), v0_(fit.v_c), g_(gravity), L_(fit.L), inertia0_(fit.inertia),
      inertia0_inv_(fit.inertia.inverse()), offsets_(fit.offsets), t_q_(t0) {
  for (std::size_t k = 0; k < offsets_.size(); ++k) bound_ = std::max(bound_, offsets_[k].norm() + fit.radii[k]);
  const Eigen::SelfAdjointEigenSolver<Mat3> principal(inertia0_);
  const Vec3 lam = principal.eigenvalues();  // ascending
  max_spin_ = std::sqrt(fit.omega.dot(L_) / lam.minCoeff());  // sqrt(2E / I_min)
  member_mass_ = fit.masses;
  // A symmetric top (two equal principal moments: a dimer or a straight chain of equal spheres, I3 < I⊥; an
  // equilateral triangle, I3 > I⊥) turns in closed form: its axis n precesses about L at |L|/I⊥ while the body
  // turns about n at (1/I3 - 1/I⊥)(L·n), so that Ω = L/I⊥ + (1/I3 - 1/I⊥)(L·n) n at every t (the torque-free
  // Euler equations; e.g. Landau & Lifshitz, Mechanics §33). Equal means within 1e-10 of the largest moment: the
  // rounding of the fit, an orientation error of at most 1e-10 rad per radian turned (the RK4 below: 1e-9).
  const double tol = 1e-10 * lam(2);
  int axis = -1;
  double I_perp = 0.0;
  if (lam(2) - lam(1) <= tol) {
    axis = 0;
    I_perp = 0.5 * (lam(1) + lam(2));
  } else if (lam(1) - lam(0) <= tol) {
    axis = 2;
    I_perp = 0.5 * (lam(0) + lam(1));
  }
  if (axis >= 0) {
    symmetric_ = true;
    axis0_ = principal.eigenvectors().col(axis).normalized();
    const double L = L_.norm();
    L_hat_ = L > 0.0 ? Vec3(L_ / L) : Vec3::UnitZ();
    precession_rate_ = L / I_perp;
    spin_rate_ = (1.0 / lam(axis) - 1.0 / I_perp) * L_.dot(axis0_);
  }
}

double RigidBody::max_orbital_speed(std::size_t k) const {
  const double two_E = inertia0_inv_.isZero() ? 0.0 : (inertia0_inv_ * L_).dot(L_);
  return std::min(max_spin_ * offsets_[k].norm(), std::sqrt(two_E / member_mass_[k]));
}

Vec3 RigidBody::centre(double t) const {
  const double tau = t - t0_;
  return x0_ + v0_ * tau + 0.5 * tau * tau * g_;
}

Vec3 RigidBody::centre_velocity(double t) const { return v0_ + (t - t0_) * g_; }

Vec3 RigidBody::omega_of(const Eigen::Quaterniond& q) const {
  const Mat3 R = q.toRotationMatrix();
  return R * (inertia0_inv_ * (R.transpose() * L_));
}

// RK4 on the unit quaternion, dq/dt = ½ (0, Ω(q)) ⊗ q, in n equal steps of at most 0.02 rad.
void RigidBody::advance(double t) const {
  if (t < t_q_) throw std::logic_error("RigidBody: orientation asked for an earlier time than before");
  const double span = t - t_q_;
  if (span == 0.0) return;
  const double w_max = std::max(omega_of(q_).norm(), 1e-300);
  const auto n = static_cast<long>(std::ceil(span * w_max / 0.02));
  const double h = span / static_cast<double>(std::max(n, 1L));
  auto deriv = [&](const Eigen::Quaterniond& q) {
    const Vec3 om = omega_of(q.normalized());
    Eigen::Quaterniond d = Eigen::Quaterniond(0.0, om.x(), om.y(), om.z()) * q;
    d.coeffs() *= 0.5;
    return d;
  };
  auto plus = [](const Eigen::Quaterniond& q, const Eigen::Quaterniond& d, double s) {
    Eigen::Quaterniond out;
    out.coeffs() = q.coeffs() + s * d.coeffs();
    return out;
  };
  Eigen::Quaterniond q = q_;
  for (long s = 0; s < std::max(n, 1L); ++s) {
    const Eigen::Quaterniond k1 = deriv(q);
    const Eigen::Quaterniond k2 = deriv(plus(q, k1, 0.5 * h));
    const Eigen::Quaterniond k3 = deriv(plus(q, k2, 0.5 * h));
    const Eigen::Quaterniond k4 = deriv(plus(q, k3, h));
    q.coeffs() += (h / 6.0) * (k1.coeffs() + 2.0 * k2.coeffs() + 2.0 * k3.coeffs() + k4.coeffs());
    q.normalize();
  }
  q_ = q;
  t_q_ = t;
}

Eigen::Quaterniond RigidBody::orientation(double t) const {
  if (symmetric_) {
    // R(τ) = Rot(L̂, |L|/I⊥ τ) · Rot(n0, ψ' τ): the second turns the body about its axis, the first carries the
    // axis around L (it keeps L·n, so ψ' stays constant).
    const double tau = t - t0_;
    return Eigen::Quaterniond(Eigen::AngleAxisd(precession_rate_ * tau, L_hat_)) *
           Eigen::Quaterniond(Eigen::AngleAxisd(spin_rate_ * tau, axis0_));
  }
  advance(t);
  return q_;
}

Vec3 RigidBody::omega(double t) const { return omega_of(orientation(t)); }

Vec3 RigidBody::omega_dot(double t) const {
  const Mat3 R = orientation(t).toRotationMatrix();
  const Mat3 I = R * inertia0_ * R.transpose();
  const Vec3 om = R * (inertia0_inv_ * (R.transpose() * L_));
  // d(IΩ)/dt = 0 with dI/dt = [Ω]× I − I [Ω]×, and I [Ω]× Ω = 0: I dΩ/dt = −Ω × (I Ω).
  return -I.ldlt().solve(om.cross(I * om));
}

Vec3 RigidBody::member_position(std::size_t k, double t) const {
  return centre(t) + orientation(t) * offsets_[k];
}

Vec3 RigidBody::member_velocity(std::size_t k, double t) const {
  const Vec3 b = orientation(t) * offsets_[k];
  return centre_velocity(t) + omega(t).cross(b);
}

Vec3 RigidBody::member_acceleration(std::size_t k, double t) const {
  const Vec3 b = orientation(t) * offsets_[k];
  const Vec3 om = omega(t);
  return g_ + omega_dot(t).cross(b) + om.cross(om.cross(b));
}

}  // namespace adem::core
