// A simulated subject: anthropometry (kinematics::arm_segments), the passive stiffness and
// damping of the human joints the exoskeleton moves, and optionally spasticity at the elbow.
// One YAML file each in config/subjects/ (the files document the format and the sources).
#pragma once

#include <string>

#include "exoservo/control/patient_envelope.hpp"
#include "exoservo/core/types.hpp"

namespace exoservo::core {
class ConfigNode;
}

namespace exoservo::sim {

using core::Vector7;

/// Velocity-dependent resistance to elbow extension with a catch, after the clinical picture of
/// spasticity (Lance 1980: a velocity-dependent increase in tonic stretch reflexes; the "catch"
/// of the Modified Ashworth / Tardieu scales). Acts against stretch (elbow extension, q̇4 < 0):
/// τ = [k (|q̇| − v₀)⁺ + τ_catch a] with a a first-order activation that rises while the stretch
/// is faster than v₀ and decays with time constant `release_s` afterwards.
struct Spasticity {
  bool enabled = false;
  double threshold_speed = 0.0;  ///< v₀, rad/s
  double gain = 0.0;             ///< k, N·m·s/rad
  double catch_torque = 0.0;     ///< τ_catch, N·m
  double onset_s = 0.05;         ///< activation rise time constant, s
  double release_s = 0.3;        ///< activation decay time constant, s
};

struct Subject {
  std::string name;
  std::string description;
  std::string source;
  int age_years = 0;
  double height_m = 0.0;
  double mass_kg = 0.0;
  Vector7 passive_stiffness = Vector7::Zero();  ///< N·m/rad, per exoskeleton joint
  Vector7 passive_damping = Vector7::Zero();    ///< N·m·s/rad
  Vector7 passive_neutral = Vector7::Zero();    ///< posture where the passive spring is relaxed, rad
  Spasticity spasticity;
  /// The range of motion and speeds the therapist allows (`envelope:`); unset: the robot's.
  control::PatientEnvelope envelope;
};

Subject load_subject(const std::string& path);
Subject parse_subject(const core::ConfigNode& root);

}  // namespace exoservo::sim
