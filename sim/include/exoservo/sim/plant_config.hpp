// How the simulated plant differs from the controllers' nominal model, the way a real exoskeleton
// with a patient in it does. Every difference is configurable and on by default; the defaults and
// their sources are in config/sim/default.yaml and docs/simulation.md.
#pragma once

#include "exoservo/core/types.hpp"

namespace exoservo::core {
class ConfigNode;
}

namespace exoservo::sim {

using core::Vector7;

struct PlantConfig {
  /// Full inertia tensors from the robot file (the nominal model keeps only their diagonal).
  bool full_inertia = true;
  /// Each exoskeleton link's mass scaled by 1 + U(−p, p) (inertia with it), its centre of mass
  /// moved by U(−c, c) per axis: CAD estimates against the machine as built.
  double mass_perturbation = 0.10;
  double com_perturbation_m = 0.01;
  /// The subject's arm segments ride on the links (the nominal model has an average arm).
  bool subject_arm = true;
  /// True joint friction: Coulomb (with stiction, MuJoCo frictionloss) plus viscous.
  Vector7 coulomb = Vector7::Zero();  ///< N·m
  Vector7 viscous = Vector7::Zero();  ///< N·m·s/rad
  /// Motor torque saturation at the robot file's joint limits.
  bool torque_saturation = true;
  /// Ticks between a command and its application (held between ticks: zero-order hold).
  int command_delay_ticks = 1;
  /// First-order lag standing for the current loop and motor electrical dynamics, s (0: none).
  double actuator_time_constant = 0.0005;
  /// Encoder quantization (counts per joint revolution; 0 = ideal) and the velocity estimate:
  /// backward difference through a first-order low-pass of this cutoff.
  Vector7 encoder_counts_per_rev = Vector7::Zero();
  double velocity_filter_hz = 50.0;
  /// Encoder zero offsets: each joint's encoder reads its link angle plus a constant drawn per
  /// seed within ± this, rad. Homing to an index pulse or a limit switch leaves a few tenths of a
  /// degree; nothing in the loop can see it.
  double encoder_zero_offset = 0.0;
  /// DH twist errors: each true α_i off the drawing by up to ± this (seeded), rad (machining and
  /// assembly of the links).
  double twist_error = 0.0;
  /// The cuff that carries the tags: a mass held to the hand by a spring-damper (soft tissue under
  /// a strap), translational, in every direction alike (sim/cuff.hpp). Off: the tags are rigid on
  /// the tool frame.
  bool cuff = false;
  double cuff_mass_kg = 0.15;
  double cuff_stiffness_n_per_m = 3000.0;
  double cuff_damping_ratio = 0.3;
  /// The harmonic drives' compliance (sim/transmission.hpp): each motor's rotor (the robot file's
  /// armature) joined to its link by a torsional spring with lost motion; the encoders read the
  /// rotors. Off: a rigid transmission, the armature on the link, the encoders reading the links.
  bool transmission = false;
  Vector7 transmission_stiffness = Vector7::Zero();  ///< N·m/rad
  double transmission_lost_motion = 0.0;             ///< rad, the dead band's whole width
  double transmission_damping_ratio = 0.05;
  /// Tests only: report the true velocity instead of the filtered difference.
  bool ideal_velocity = false;
  /// The human joints' passive stiffness and damping (from the subject file).
  bool human_passive = true;
  /// Spasticity as the subject file describes it (only spastic subjects have it enabled).
  bool spasticity = true;
  /// External torque disturbance: low-pass-filtered Gaussian noise, per joint standard deviation.
  bool disturbance = false;
  Vector7 disturbance_std = Vector7::Zero();  ///< N·m
  double disturbance_bandwidth_hz = 2.0;
  /// Mechanical end stops this far beyond Table 2, rad.
  double end_stop_margin = core::deg_to_rad(5.0);
  /// The joints' brakes (spring-applied, released by current, as exoskeleton drives have): once
  /// engaged they hold up to this multiple of each joint's max_torque, by friction on the joint
  /// (no sensor involved), after this engagement delay (typical of such brakes: 10–40 ms).
  double brake_holding_factor = 2.0;
  double brake_engage_s = 0.02;
};

/// Reads the `plant:` section of a session file; unknown keys and out-of-range values are errors.
PlantConfig parse_plant_config(const core::ConfigNode& node);

}  // namespace exoservo::sim
