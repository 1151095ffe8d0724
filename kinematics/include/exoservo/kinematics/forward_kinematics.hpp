// Forward kinematics of the modified DH chain into a caller-owned workspace. Everything else
// (Jacobians, regressor, dynamics) reads the frames computed here, so one FK pass per tick serves
// all of them. Real-time safe: noexcept, no allocation.
#pragma once

#include <array>
#include <limits>

#include "exoservo/kinematics/robot_model.hpp"

namespace exoservo::kinematics {

inline constexpr double kNoTwist = std::numeric_limits<double>::quiet_NaN();  ///< Frames::alpha before any pass

/// Frames of the chain at one configuration. Arrays are indexed by joint number minus one:
/// element i describes frame i+1 of Table 1 (frame 0 is the base).
struct Frames {
  std::array<Matrix3, kDof> R_parent;  ///< R_{i-1,i}: orientation of frame i in frame i-1
  std::array<Vector3, kDof> p_parent;  ///< origin of frame i in frame i-1 (fixed in frame i-1)
  std::array<Matrix3, kDof> R_base;    ///< R_{0,i}
  std::array<Vector3, kDof> o_base;    ///< origin of frame i in the base frame
  Isometry3 T_base_tool = Isometry3::Identity();
  /// The twists the last pass used, with their cosine and sine: α is a constant of a model, so a
  /// workspace filled again on the same model takes half the trigonometry. They are taken again
  /// where α differs, to the bit and the sign of a zero (NaN at first: the first pass takes them).
  std::array<double, kDof> alpha = {kNoTwist, kNoTwist, kNoTwist, kNoTwist, kNoTwist, kNoTwist, kNoTwist};
  std::array<double, kDof> cos_alpha{};
  std::array<double, kDof> sin_alpha{};
};

/// The chain's lengths: each DH row's d and the tool offset, the parts of the model that the
/// kinematic parameters of seed 001 estimate. Rotations never depend on them.
struct ChainLengths {
  std::array<double, kDof> d{};
  Vector3 tool = Vector3::Zero();  ///< tool origin in frame 7, m
};
/// The model's own lengths.
ChainLengths chain_lengths(const RobotModel& model) noexcept;

/// Fills `frames` for configuration q (rad).
void forward_kinematics(const RobotModel& model, const Vector7& q, Frames& frames) noexcept;
/// The same with `lengths` in place of the model's: an estimated arm on an immutable model.
void forward_kinematics(const RobotModel& model, const ChainLengths& lengths, const Vector7& q,
                        Frames& frames) noexcept;

/// The tool position (base frame) that forward_kinematics(model, lengths, q) gives, from the
/// rotations of `frames` computed at q with any lengths: rotations do not depend on the lengths,
/// so an estimate whose lengths changed since needs only this sum, not a new pass. The sum is
/// formed as forward_kinematics forms it, so the two agree to the last bit.
Vector3 tool_position(const RobotModel& model, const ChainLengths& lengths, const Frames& frames) noexcept;
/// Pose of frame `link` (0 = base, 1..7) in the base frame.
Isometry3 frame_pose(const Frames& frames, int link) noexcept;

}  // namespace exoservo::kinematics
