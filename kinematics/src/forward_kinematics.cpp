#include "exoservo/kinematics/forward_kinematics.hpp"

#include <cmath>

namespace exoservo::kinematics {
namespace {

// Origin of frame i in frame i−1 (the RotX(α) TransX(a) ... TransZ(d) of one DH row): the only
// place the lengths enter the chain.
Vector3 dh_offset(const DhRow& dh) noexcept {
  return Vector3(dh.a, -std::sin(dh.alpha) * dh.d, std::cos(dh.alpha) * dh.d);
}

}  // namespace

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
    frames.p_parent[k] = dh_offset(dh);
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
  for (std::size_t k = 0; k < static_cast<std::size_t>(kDof); ++k) {
    o += R * dh_offset(model.joints[k].dh);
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
