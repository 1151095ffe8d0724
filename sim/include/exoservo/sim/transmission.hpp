// The joints' harmonic drives, as a two-mass flexible joint (Spong 1987): each motor's rotor, with
// its inertia reflected through the gear (the robot file's armature), is joined to its link by the
// drive's torsional spring, which passes no torque inside its lost motion. The motor drives the
// rotor; the spring drives the link; the Hall-sensor encoders sit on the motor side, so they read
// the rotor, not the link. A rigid transmission would let the encoders see the link exactly and
// hide the sag of the link under its load and the drive's ringing at each reversal.
// The drive's friction (the wave generator's bearing, the motor's) and the brake act on the motor
// side, as in Spong's and Tuttle and Seering's models: a braked rotor holds its link through the
// spring. Rotor kinetic energy from the links' motion (gyroscopic coupling) is neglected, as in
// Spong's model: the rotors spin ~100× faster than the links they drive.
#pragma once

#include "exoservo/core/types.hpp"

namespace exoservo::sim {

struct TransmissionParameters {
  core::Vector7 rotor_inertia = core::Vector7::Zero();  ///< reflected to the joint, kg·m²
  core::Vector7 stiffness = core::Vector7::Zero();      ///< N·m/rad, at the joint
  double lost_motion = 0.0;                             ///< rad, the dead band's whole width
  /// Of each rotor against its link held still (c = 2 ζ √(K J_rotor)); the rotor–link mode,
  /// faster, gets ζ ω_mode / ω_held of critical.
  double damping_ratio = 0.0;
  core::Vector7 coulomb = core::Vector7::Zero();  ///< the drive's friction, with stiction, N·m
  core::Vector7 viscous = core::Vector7::Zero();  ///< N·m·s/rad
};

class HarmonicDrives {
 public:
  /// Throws InputError (naming plant.transmission's fields) when a rotor has no inertia or when
  /// the tick cannot integrate a joint's ringing: `link_inertia` is each link's inertia about its
  /// axis as its drive sees it (SimulatedExoskeleton passes 1 / (M⁻¹)_jj, the other joints free,
  /// without the rotors: the least, so the fastest ringing).
  HarmonicDrives(const TransmissionParameters& parameters, const core::Vector7& link_inertia, double dt);

  /// The rotors at rest where the links at `q_link` are held against `load` (the torque each drive
  /// must pass to hold them): each spring wound by load / K beyond its lost motion.
  void reset(const core::Vector7& q_link, const core::Vector7& dq_link, const core::Vector7& load) noexcept;
  /// The torque each drive passes to its link now (spring beyond the lost motion, and its damping).
  core::Vector7 torque_on_link(const core::Vector7& q_link, const core::Vector7& dq_link) const noexcept;
  /// One tick of the rotors (semi-implicit Euler), driven by the motors' torque against
  /// `on_link`, what the drives passed to the links during the same tick, and their friction: a
  /// rotor the friction can stop within the tick stops and sticks (stiction), exactly, where
  /// MuJoCo's soft friction constraint on a rigid joint lets a loaded joint creep.
  void advance(const core::Vector7& motor_torque, const core::Vector7& on_link) noexcept;
  /// The brakes on the motor shafts: each rotor held by friction up to `holding` (N·m), until
  /// released (the drive's own friction again).
  void engage_brakes(const core::Vector7& holding) noexcept;
  void release_brakes() noexcept;

  const core::Vector7& rotor_position() const noexcept { return theta_; }
  const core::Vector7& rotor_velocity() const noexcept { return dtheta_; }

 private:
  core::Vector7 inertia_;
  core::Vector7 stiffness_;
  core::Vector7 damping_;  ///< N·m·s/rad
  core::Vector7 coulomb_;
  core::Vector7 viscous_;
  core::Vector7 friction_;  ///< what holds the rotors now: their Coulomb friction, or the brakes
  double half_band_;
  double dt_;
  core::Vector7 theta_ = core::Vector7::Zero();
  core::Vector7 dtheta_ = core::Vector7::Zero();
};

}  // namespace exoservo::sim
