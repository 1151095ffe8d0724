// What only a simulator (or a recording made beside one) knows of a tick: the plant's true state
// and where the hand really was. Kept apart from what the controller knows (control::TickRecord),
// so nothing on the control path can read it; the report scores one against the other.
#pragma once

#include "exoservo/core/types.hpp"

namespace exoservo::core {

struct TruthSample {
  double t = 0.0;                      ///< the tick's loop time, s
  Vector7 q = Vector7::Zero();         ///< true joint positions, rad
  Vector7 dq = Vector7::Zero();        ///< true joint velocities, rad/s
  Vector7 tau_joint = Vector7::Zero(); ///< what the motors applied (delay, lag, saturation; on the rotors through compliant drives), N·m
  /// True tool position, in the task's frame (the true camera frame for a Cartesian task, the base
  /// frame for a joint one), m.
  Vector3 x = Vector3::Zero();
  /// Where the reference puts the true tool (joint tasks: the true model at q_ref; Cartesian tasks:
  /// x_ref itself, the reference being a position), m.
  Vector3 x_ref = Vector3::Zero();
  /// The same two in the base (the patient's) frame. A Cartesian path is prescribed there, as
  /// offsets from where the hand was first seen; the loop maps them into the camera frame through
  /// its calibration, so a calibration's rotation of the whole path shows here and not in x − x_ref
  /// (control/base_frame_reference.hpp). Joint tasks: x and x_ref.
  Vector3 x_base = Vector3::Zero();
  Vector3 x_ref_base = Vector3::Zero();
  /// The true hand (tool) pose in the true camera frame.
  Isometry3 T_cam_tool = Isometry3::Identity();
  double orientation_error_rad = 0.0;  ///< angle from the held orientation R_ref to the true hand's
  double swivel_rad = 0.0;             ///< the true elbow swivel angle (kinematics/swivel_angle.hpp)
};

}  // namespace exoservo::core
