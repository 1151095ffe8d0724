#include "exoservo/adaptive/estimated_kinematics.hpp"

#include "exoservo/kinematics/dynamics.hpp"

namespace exoservo::adaptive {

EstimatedKinematics::EstimatedKinematics(const kinematics::RobotModel& model, const Isometry3& T_cam_base)
    : model_(model),
      T_cam_base_(T_cam_base),
      gamma_(start_gamma(model)),
      lengths_(kinematics::chain_lengths(model)) {
  evaluate(Vector7::Zero());
}

void EstimatedKinematics::evaluate(const Vector7& q) noexcept {
  q_ = q;
  kinematics::forward_kinematics(model_, lengths_, q, frames_);
  T_cam_tool_ = T_cam_base_ * frames_.T_base_tool;
  M_valid_ = false;
  bias_valid_ = false;
}

const core::Matrix7& EstimatedKinematics::mass_matrix() const noexcept {
  if (!M_valid_) {
    M_ = kinematics::mass_matrix(model_, frames_);
    M_valid_ = true;
  }
  return M_;
}

const Vector7& EstimatedKinematics::bias(const Vector7& dq) const noexcept {
  if (!bias_valid_ || dq != bias_dq_) {
    bias_ = kinematics::inverse_dynamics(model_, frames_, dq, Vector7::Zero());
    bias_dq_ = dq;
    bias_valid_ = true;
  }
  return bias_;
}

AnchorKinematics EstimatedKinematics::anchor_at(const Vector7& q, const Vector7& dq) const noexcept {
  AnchorKinematics a;
  a.q = q;
  kinematics::forward_kinematics(model_, lengths_, q, a.frames);
  a.W = T_cam_base_.linear() * kinematics::position_regressor(a.frames);
  a.Q = T_cam_base_.linear() * kinematics::velocity_regressor(a.frames, dq);
  return a;
}

Isometry3 EstimatedKinematics::pose_at_anchor(const AnchorKinematics& anchor) const noexcept {
  Isometry3 T_base_tool = Isometry3::Identity();
  T_base_tool.linear() = anchor.frames.T_base_tool.linear();
  T_base_tool.translation() = kinematics::tool_position(model_, lengths_, anchor.frames);
  return T_cam_base_ * T_base_tool;
}

void EstimatedKinematics::set_gamma(const Vector5& gamma) noexcept {
  gamma_ = gamma;
  lengths_ = kinematics::chain_lengths(model_, gamma);
}

}  // namespace exoservo::adaptive
