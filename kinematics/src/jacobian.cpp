#include "exoservo/kinematics/jacobian.hpp"

namespace exoservo::kinematics {
namespace {

// Columns j < link of [z_j × (p − o_j); z_j]; the rest stay zero (they do not move the point).
Matrix67 jacobian_at(const Frames& frames, int link, const Vector3& p) noexcept {
  Matrix67 J = Matrix67::Zero();
  for (int j = 0; j < link; ++j) {
    const auto k = static_cast<std::size_t>(j);
    const Vector3 z = frames.R_base[k].col(2);
    J.block<3, 1>(0, j) = z.cross(p - frames.o_base[k]);
    J.block<3, 1>(3, j) = z;
  }
  return J;
}

// d/dt [z_j × (p − o_j); z_j] = [ż_j × (p − o_j) + z_j × (ṗ − ȯ_j); ż_j] with ż_j = ω_j × z_j.
// ω_j, ȯ_j follow outward: the origin of frame j is fixed in frame j−1, so
// ȯ_j = ȯ_{j−1} + ω_{j−1} × (o_j − o_{j−1}) and ω_j = ω_{j−1} + z_j q̇_j.
Matrix67 jacobian_derivative_at(const Frames& frames, int link, const Vector3& p, const Vector7& dq) noexcept {
  Matrix67 J_dot = Matrix67::Zero();
  Vector3 omega = Vector3::Zero();
  Vector3 v_origin = Vector3::Zero();
  Vector3 o_prev = Vector3::Zero();
  std::array<Vector3, kDof> omega_of{};
  std::array<Vector3, kDof> v_of{};
  for (int j = 0; j < link; ++j) {
    const auto k = static_cast<std::size_t>(j);
    v_origin += omega.cross(frames.o_base[k] - o_prev);
    o_prev = frames.o_base[k];
    omega += frames.R_base[k].col(2) * dq[j];
    omega_of[k] = omega;
    v_of[k] = v_origin;
  }
  const auto last = static_cast<std::size_t>(link - 1);
  const Vector3 v_point = v_of[last] + omega_of[last].cross(p - frames.o_base[last]);
  for (int j = 0; j < link; ++j) {
    const auto k = static_cast<std::size_t>(j);
    const Vector3 z = frames.R_base[k].col(2);
    const Vector3 z_dot = omega_of[k].cross(z);
    J_dot.block<3, 1>(0, j) = z_dot.cross(p - frames.o_base[k]) + z.cross(v_point - v_of[k]);
    J_dot.block<3, 1>(3, j) = z_dot;
  }
  return J_dot;
}

Vector3 point_in_base(const Frames& frames, int link, const Vector3& p_link) noexcept {
  const auto k = static_cast<std::size_t>(link - 1);
  return frames.o_base[k] + frames.R_base[k] * p_link;
}

bool valid_link(int link) noexcept { return link >= 1 && link <= kDof; }

}  // namespace

Matrix67 tool_jacobian(const Frames& frames) noexcept {
  return jacobian_at(frames, kDof, frames.T_base_tool.translation());
}

Matrix67 point_jacobian(const Frames& frames, int link, const Vector3& p_link) noexcept {
  if (!valid_link(link)) {
    return Matrix67::Constant(std::numeric_limits<double>::quiet_NaN());
  }
  return jacobian_at(frames, link, point_in_base(frames, link, p_link));
}

Matrix67 tool_jacobian_derivative(const Frames& frames, const Vector7& dq) noexcept {
  return jacobian_derivative_at(frames, kDof, frames.T_base_tool.translation(), dq);
}

Matrix67 point_jacobian_derivative(const Frames& frames, int link, const Vector3& p_link, const Vector7& dq) noexcept {
  if (!valid_link(link)) {
    return Matrix67::Constant(std::numeric_limits<double>::quiet_NaN());
  }
  return jacobian_derivative_at(frames, link, point_in_base(frames, link, p_link), dq);
}

}  // namespace exoservo::kinematics
