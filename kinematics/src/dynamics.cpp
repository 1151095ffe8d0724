#include "exoservo/kinematics/dynamics.hpp"

#include <Eigen/Cholesky>

namespace exoservo::kinematics {
namespace {

const Vector3 kZ = Vector3::UnitZ();

// Recursive Newton–Euler in link frames (Craig 1989, eqs. 6.45–6.53). `base_acceleration` is the
// fictitious acceleration of frame 0 that stands for gravity, v̇_0 = −g (zero to leave gravity out).
Vector7 newton_euler(const RobotModel& model, const Frames& frames, const Vector7& dq, const Vector7& ddq,
                     const Vector3& base_acceleration) noexcept {
  std::array<Vector3, kDof> force;   // F_i = m_i v̇_Ci
  std::array<Vector3, kDof> moment;  // N_i = I_i ω̇_i + ω_i × I_i ω_i
  Vector3 omega = Vector3::Zero();
  Vector3 omega_dot = Vector3::Zero();
  Vector3 v_dot = base_acceleration;
  for (int i = 0; i < kDof; ++i) {
    const auto k = static_cast<std::size_t>(i);
    const Matrix3 Rt = frames.R_parent[k].transpose();
    const Vector3& p = frames.p_parent[k];
    v_dot = Rt * (omega_dot.cross(p) + omega.cross(omega.cross(p)) + v_dot);
    const Vector3 omega_in = Rt * omega;
    omega = omega_in + dq[i] * kZ;
    omega_dot = Rt * omega_dot + omega_in.cross(dq[i] * kZ) + ddq[i] * kZ;
    const RigidBody& body = model.joints[k].link;
    const Vector3 v_dot_com = omega_dot.cross(body.com) + omega.cross(omega.cross(body.com)) + v_dot;
    force[k] = body.mass * v_dot_com;
    moment[k] = body.inertia * omega_dot + omega.cross(body.inertia * omega);
  }
  Vector7 tau;
  Vector3 f = Vector3::Zero();
  Vector3 n = Vector3::Zero();
  for (int i = kDof - 1; i >= 0; --i) {
    const auto k = static_cast<std::size_t>(i);
    const Vector3& com = model.joints[k].link.com;
    Vector3 f_child = Vector3::Zero();
    Vector3 n_child = Vector3::Zero();
    if (i + 1 < kDof) {
      const Matrix3& R = frames.R_parent[k + 1];
      f_child = R * f;
      n_child = R * n + frames.p_parent[k + 1].cross(f_child);
    }
    n = moment[k] + n_child + com.cross(force[k]);
    f = f_child + force[k];
    tau[i] = n.z() + model.joints[k].armature * ddq[i];
  }
  return tau;
}

}  // namespace

Matrix7 mass_matrix(const RobotModel& model, const Frames& frames) noexcept {
  // Composite-rigid-body algorithm. Composite bodies are kept about the frame origin, in frame
  // coordinates: mass m, first moment h = m c and rotational inertia I_o.
  std::array<double, kDof> m{};
  std::array<Vector3, kDof> h;
  std::array<Matrix3, kDof> I_o;
  for (int i = 0; i < kDof; ++i) {
    const auto k = static_cast<std::size_t>(i);
    const RigidBody& body = model.joints[k].link;
    m[k] = body.mass;
    h[k] = body.mass * body.com;
    I_o[k] =
        body.inertia + body.mass * (body.com.squaredNorm() * Matrix3::Identity() - body.com * body.com.transpose());
  }
  for (int i = kDof - 1; i >= 1; --i) {
    // Move composite i into its parent's frame: r' = R r + p, so
    // I' = R I Rᵀ + m (|p|² 1 − p pᵀ) + 2 (p·h') 1 − (h' pᵀ + p h'ᵀ) with h' = R h.
    const auto k = static_cast<std::size_t>(i);
    const Matrix3& R = frames.R_parent[k];
    const Vector3& p = frames.p_parent[k];
    const Vector3 h_rot = R * h[k];
    m[k - 1] += m[k];
    h[k - 1] += h_rot + m[k] * p;
    I_o[k - 1] += R * I_o[k] * R.transpose() + m[k] * (p.squaredNorm() * Matrix3::Identity() - p * p.transpose()) +
                  2.0 * p.dot(h_rot) * Matrix3::Identity() - (h_rot * p.transpose() + p * h_rot.transpose());
  }
  Matrix7 M;
  for (int j = 0; j < kDof; ++j) {
    const auto k = static_cast<std::size_t>(j);
    // Wrench that gives composite j a unit acceleration about z_j at rest: f = z × h, n = I_o z.
    Vector3 f = kZ.cross(h[k]);
    Vector3 n = I_o[k] * kZ;
    M(j, j) = n.z() + model.joints[k].armature;
    for (int i = j; i >= 1; --i) {
      const auto c = static_cast<std::size_t>(i);
      f = frames.R_parent[c] * f;
      n = frames.R_parent[c] * n + frames.p_parent[c].cross(f);
      M(i - 1, j) = n.z();
      M(j, i - 1) = n.z();
    }
  }
  return M;
}

Vector7 coriolis_torque(const RobotModel& model, const Frames& frames, const Vector7& dq) noexcept {
  return newton_euler(model, frames, dq, Vector7::Zero(), Vector3::Zero());
}

Vector7 gravity_torque(const RobotModel& model, const Frames& frames) noexcept {
  return newton_euler(model, frames, Vector7::Zero(), Vector7::Zero(), -model.gravity);
}

Vector7 inverse_dynamics(const RobotModel& model, const Frames& frames, const Vector7& dq,
                         const Vector7& ddq) noexcept {
  return newton_euler(model, frames, dq, ddq, -model.gravity);
}

Vector7 forward_dynamics(const RobotModel& model, const Frames& frames, const Vector7& dq,
                         const Vector7& tau) noexcept {
  const Vector7 bias = newton_euler(model, frames, dq, Vector7::Zero(), -model.gravity);
  return Eigen::LLT<Matrix7>(mass_matrix(model, frames)).solve(tau - bias);
}

Matrix7 coriolis_matrix(const RobotModel& model, const Frames& frames, const Vector7& dq) noexcept {
  // b(v) = C(q, v) v = Σ_jk Γ_ijk v_j v_k is a quadratic form whose Christoffel symbols Γ_ijk are
  // symmetric in (j, k). Polarisation recovers the bilinear form, and with it the Christoffel
  // Coriolis matrix: C_ij = Σ_k Γ_ijk q̇_k = ½ [b(e_j + q̇) − b(e_j) − b(q̇)]_i.
  const auto b = [&](const Vector7& v) { return newton_euler(model, frames, v, Vector7::Zero(), Vector3::Zero()); };
  const Vector7 b_dq = b(dq);
  Matrix7 C;
  for (int j = 0; j < kDof; ++j) {
    const Vector7 e = Vector7::Unit(j);
    C.col(j) = 0.5 * (b(e + dq) - b(e) - b_dq);
  }
  return C;
}

double kinetic_energy(const RobotModel& model, const Frames& frames, const Vector7& dq) noexcept {
  return 0.5 * dq.dot(mass_matrix(model, frames) * dq);
}

double potential_energy(const RobotModel& model, const Frames& frames) noexcept {
  double energy = 0.0;
  for (int i = 0; i < kDof; ++i) {
    const auto k = static_cast<std::size_t>(i);
    const RigidBody& body = model.joints[k].link;
    const Vector3 c_base = frames.o_base[k] + frames.R_base[k] * body.com;
    energy -= body.mass * model.gravity.dot(c_base);
  }
  return energy;
}

}  // namespace exoservo::kinematics
