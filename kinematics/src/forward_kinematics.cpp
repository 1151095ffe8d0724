#include "exoservo/kinematics/forward_kinematics.hpp"

#include <cmath>

namespace exoservo::kinematics {
namespace {

// Origin of frame i in frame i−1, (a, −sin α · d, cos α · d): the TransX(a) and TransZ(d) of one
// DH row seen through its RotX(α), whose sin and cos R_parent already holds (its last column is
// (0, −sin α, cos α)). The only place the lengths enter the chain.
Vector3 dh_offset(const DhRow& dh, double d, const Matrix3& R_parent) noexcept {
  return Vector3(dh.a, R_parent(1, 2) * d, R_parent(2, 2) * d);
}

}  // namespace

ChainLengths chain_lengths(const RobotModel& model) noexcept {
  ChainLengths lengths;
  for (std::size_t k = 0; k < lengths.d.size(); ++k) {
    lengths.d[k] = model.joints[k].dh.d;
  }
  lengths.tool = model.T_link7_tool.translation();
  return lengths;
}

void forward_kinematics(const RobotModel& model, const Vector7& q, Frames& frames) noexcept {
  forward_kinematics(model, chain_lengths(model), q, frames);
}

void forward_kinematics(const RobotModel& model, const ChainLengths& lengths, const Vector7& q,
                        Frames& frames) noexcept {
  Matrix3 R = Matrix3::Identity();
  Vector3 o = Vector3::Zero();
  for (int i = 0; i < kDof; ++i) {
    const auto k = static_cast<std::size_t>(i);
    const DhRow& dh = model.joints[k].dh;
    // T_{i-1,i} = RotX(α) TransX(a) RotZ(θ) TransZ(d)  (Craig's modified DH).
    if (!(frames.alpha[k] == dh.alpha && std::signbit(frames.alpha[k]) == std::signbit(dh.alpha))) {
      frames.alpha[k] = dh.alpha;
      frames.cos_alpha[k] = std::cos(dh.alpha);
      frames.sin_alpha[k] = std::sin(dh.alpha);
    }
    const double ca = frames.cos_alpha[k];
    const double sa = frames.sin_alpha[k];
    const double theta = q[i] + dh.theta_offset;
    const double ct = std::cos(theta);
    const double st = std::sin(theta);
    Matrix3& Rl = frames.R_parent[k];
    // clang-format off
    Rl << ct,      -st,      0.0,
          st * ca,  ct * ca, -sa,
          st * sa,  ct * sa,  ca;
    // clang-format on
    frames.p_parent[k] = dh_offset(dh, lengths.d[k], Rl);
    o += R * frames.p_parent[k];
    R = R * Rl;
    frames.R_base[k] = R;
    frames.o_base[k] = o;
  }
  frames.T_base_tool.linear() = R * model.T_link7_tool.linear();
  frames.T_base_tool.translation() = o + R * lengths.tool;
}

Vector3 tool_position(const RobotModel& model, const ChainLengths& lengths, const Frames& frames) noexcept {
  Vector3 o = Vector3::Zero();
  Matrix3 R = Matrix3::Identity();
  for (std::size_t k = 0; k < static_cast<std::size_t>(kDof); ++k) {
    o += R * dh_offset(model.joints[k].dh, lengths.d[k], frames.R_parent[k]);
    R = frames.R_base[k];
  }
  return o + R * lengths.tool;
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
