// What the loop believes of the arm's geometry, evaluated once per tick (pinocchio's Model/Data
// split): the robot model is immutable; this workspace holds the estimate γ̂ of the kinematic
// parameters (seed 001 eq. 5: d_e, d_w and the tool offset) as chain lengths beside it, and the
// calibration T_cam_base, and `evaluate(q)` runs forward kinematics once into frames that the
// fusion, the control law, the dynamics and the tracker's prior all read (the dynamics take the
// links' positions from the frames, so they follow γ̂ too). The adaptation law (22) changes γ̂
// only through set_gamma(), once, at the end of a tick.
//
// Camera measurements are anchored at older joints (their capture time). Orientations do not
// depend on γ, so an anchor's rotations are computed once when its measurement arrives
// (anchor_at) and its pose under the current γ̂ costs one sum of seven rotated offsets per tick
// (pose_at_anchor, kinematics::tool_position), not a second forward kinematics pass.
#pragma once

#include "exoservo/kinematics/forward_kinematics.hpp"
#include "exoservo/kinematics/regressor.hpp"

namespace exoservo::adaptive {

using core::Isometry3;
using core::Matrix3;
using core::Vector3;
using core::Vector7;
using kinematics::Matrix35;
using kinematics::Vector5;

/// The γ-free kinematic terms of the hand at one configuration and velocity.
struct AnchorKinematics {
  Vector7 q = Vector7::Zero();
  Matrix35 W = Matrix35::Zero();  ///< R_cam_base W(q): the position regressor, camera frame
  Matrix35 Q = Matrix35::Zero();  ///< R_cam_base Q(q, q̇): eq. (5)'s velocity regressor, camera frame
  kinematics::Frames frames;      ///< the chain's rotations at q (their positions are not used)
};

class EstimatedKinematics {
 public:
  /// `model`: the loop's nominal model (γ̂ starts at start_gamma(model)); `T_cam_base`: the calibration.
  EstimatedKinematics(const kinematics::RobotModel& model, const Isometry3& T_cam_base);

  /// γ̂'s start for a nominal model, the one definition the loop and the adaptive laws' bounds
  /// share: its kinematic parameters (seed 001 eq. 5), the nominal lengths and tool offset.
  static Vector5 start_gamma(const kinematics::RobotModel& model) noexcept {
    return kinematics::kinematic_parameters(model);
  }

  /// Forward kinematics at q with the current γ̂: the tick's one pass. Real-time safe.
  void evaluate(const Vector7& q) noexcept;
  const kinematics::Frames& frames() const noexcept { return frames_; }
  /// The joints of the last evaluate().
  const Vector7& q() const noexcept { return q_; }
  /// The predicted hand pose at q, camera frame: T_cam_base T_base_tool(q; γ̂).
  const Isometry3& T_cam_tool() const noexcept { return T_cam_tool_; }

  /// The γ-free terms at q, q̇ (one forward kinematics pass; at the camera's rate, not the loop's).
  AnchorKinematics anchor_at(const Vector7& q, const Vector7& dq) const noexcept;
  /// The hand's pose at an anchor under the current γ̂, camera frame.
  Isometry3 pose_at_anchor(const AnchorKinematics& anchor) const noexcept;

  const Vector5& gamma() const noexcept { return gamma_; }
  /// The adaptation's new estimate, applied from the next evaluate(). Real-time safe.
  void set_gamma(const Vector5& gamma) noexcept;
  /// The nominal model (immutable): with frames() it gives the dynamics of the estimated arm.
  const kinematics::RobotModel& model() const noexcept { return model_; }
  /// That dynamics at this tick's q: M̄(q), and C̄(q, q̇) q̇ + Ḡ(q) (one Newton–Euler pass at
  /// q̈ = 0) at a velocity. Each is computed at its first use after evaluate() (the bias again
  /// for another q̇), so that the law and the joint observer's drive share one evaluation a tick:
  /// 0.9 and 0.75 µs of the pose task's budget (docs/results.md, "Joint observer"). A cache behind
  /// const: the control thread's only; the reference returned holds until the next call.
  const core::Matrix7& mass_matrix() const noexcept;
  const Vector7& bias(const Vector7& dq) const noexcept;
  /// The chain's lengths under γ̂.
  const kinematics::ChainLengths& lengths() const noexcept { return lengths_; }
  const Isometry3& T_cam_base() const noexcept { return T_cam_base_; }

 private:
  const kinematics::RobotModel model_;
  Isometry3 T_cam_base_;
  Vector5 gamma_;
  kinematics::ChainLengths lengths_;
  Vector7 q_ = Vector7::Zero();
  kinematics::Frames frames_;
  Isometry3 T_cam_tool_ = Isometry3::Identity();
  // The dynamics' cache of this tick's frames (a cache behind const accessors: mutable).
  mutable core::Matrix7 M_ = core::Matrix7::Zero();
  mutable Vector7 bias_ = Vector7::Zero();
  mutable Vector7 bias_dq_ = Vector7::Zero();
  mutable bool M_valid_ = false;
  mutable bool bias_valid_ = false;
};

}  // namespace exoservo::adaptive
