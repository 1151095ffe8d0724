#include "exoservo/kinematics/regressor.hpp"

namespace exoservo::kinematics {
namespace {

constexpr std::size_t kUpperArmIndex = kUpperArmJoint - 1;
constexpr std::size_t kForearmIndex = kForearmJoint - 1;
constexpr std::size_t kLastIndex = kDof - 1;

}  // namespace

Vector5 kinematic_parameters(const RobotModel& model) noexcept {
  Vector5 gamma;
  gamma << model.joints[kUpperArmIndex].dh.d, model.joints[kForearmIndex].dh.d, model.T_link7_tool.translation();
  return gamma;
}

RobotModel with_kinematic_parameters(const RobotModel& model, const Vector5& gamma) {
  RobotModel out = model;
  out.joints[kUpperArmIndex].dh.d = gamma[kUpperArm];
  out.joints[kForearmIndex].dh.d = gamma[kForearm];
  out.T_link7_tool.translation() = gamma.tail<3>();
  return out;
}

ChainLengths chain_lengths(const RobotModel& model, const Vector5& gamma) noexcept {
  ChainLengths lengths = chain_lengths(model);
  lengths.d[kUpperArmIndex] = gamma[kUpperArm];
  lengths.d[kForearmIndex] = gamma[kForearm];
  lengths.tool = gamma.tail<3>();
  return lengths;
}

Matrix35 position_regressor(const Frames& frames) noexcept {
  // d_i enters the position along z_i (the TransZ(d_i) of the DH row); t along R_07.
  Matrix35 W;
  W.col(kUpperArm) = frames.R_base[kUpperArmIndex].col(2);
  W.col(kForearm) = frames.R_base[kForearmIndex].col(2);
  W.rightCols<3>() = frames.R_base[kLastIndex];
  return W;
}

Vector3 fixed_position(const RobotModel& model, const Frames& frames) noexcept {
  return frames.T_base_tool.translation() - position_regressor(frames) * kinematic_parameters(model);
}

Matrix35 velocity_regressor(const Frames& frames, const Vector7& dq) noexcept {
  // Q = dW/dt: ż_i = ω_i × z_i and Ṙ_07 = [ω_7]× R_07, with ω_i = Σ_{j≤i} z_j q̇_j.
  Vector3 omega = Vector3::Zero();
  Matrix35 Q;
  for (int j = 0; j < kDof; ++j) {
    const auto k = static_cast<std::size_t>(j);
    omega += frames.R_base[k].col(2) * dq[j];
    if (k == kUpperArmIndex) {
      Q.col(kUpperArm) = omega.cross(frames.R_base[k].col(2));
    } else if (k == kForearmIndex) {
      Q.col(kForearm) = omega.cross(frames.R_base[k].col(2));
    }
  }
  for (int c = 0; c < 3; ++c) {
    Q.col(kToolX + c) = omega.cross(frames.R_base[kLastIndex].col(c));
  }
  return Q;
}

}  // namespace exoservo::kinematics
