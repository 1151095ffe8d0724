#include "exoservo/kinematics/forward_kinematics.hpp"

#include <cmath>

namespace exoservo::kinematics {

void forward_kinematics(const RobotModel& model, const Vector7& q, Frames& frames) noexcept {
  Matrix3 R = Matrix3::Identity();
  Vector3 o = Vector3::Zero();
  for (int i = 0; i < kDof; ++i) {
    const auto k = static_cast<std::size_t>(i);
    const DhRow& dh = model.joints[k].dh;
    // T_{i-1,i} = RotX(α) TransX(a) RotZ(θ) TransZ(d)  (Craig's modified DH).
    const double ca = std::cos(dh.alpha);
    const double sa = std::sin(dh.alpha);
    const double theta = q[i] + dh.theta_offset;
    const double ct = std::cos(theta);
    const double st = std::sin(theta);
    Matrix3& Rl = frames.R_parent[k];
    // clang-format off
    Rl << ct,      -st,      0.0,
          st * ca,  ct * ca, -sa,
          st * sa,  ct * sa,  ca;
    // clang-format on
    frames.p_parent[k] = Vector3(dh.a, -sa * dh.d, ca * dh.d);
    o += R * frames.p_parent[k];
    R = R * Rl;
    frames.R_base[k] = R;
    frames.o_base[k] = o;
  }
  frames.T_base_tool.linear() = R * model.T_link7_tool.linear();
  frames.T_base_tool.translation() = o + R * model.T_link7_tool.translation();
}

Vector3 tool_position(const RobotModel& model, const Frames& frames) noexcept {
  Vector3 o = Vector3::Zero();
  Matrix3 R = Matrix3::Identity();
  for (int i = 0; i < kDof; ++i) {
    const auto k = static_cast<std::size_t>(i);
    const DhRow& dh = model.joints[k].dh;
    const double ca = std::cos(dh.alpha);
    const double sa = std::sin(dh.alpha);
    o += R * Vector3(dh.a, -sa * dh.d, ca * dh.d);
    R = frames.R_base[k];
  }
  return o + R * model.T_link7_tool.translation();
}

Isometry3 frame_pose(const Frames& frames, int link) noexcept {
  Isometry3 T = Isometry3::Identity();
  if (link >= 1 && link <= kDof) {
    T.linear() = frames.R_base[static_cast<std::size_t>(link - 1)];
    T.translation() = frames.o_base[static_cast<std::size_t>(link - 1)];
  }
  return T;
}

}  // namespace exoservo::kinematics
