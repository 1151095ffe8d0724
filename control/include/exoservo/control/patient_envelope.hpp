// The patient's envelope: the range of motion and the joint speeds a therapist allows this
// patient, narrower than the robot's workspace (seed 001 Table 2) and speeds. Read from the
// subject file's `envelope:` section; the supervisor holds every session inside it, and a
// session whose exercise leaves it is refused before it starts.
#pragma once

#include <limits>
#include <string>

#include "exoservo/core/types.hpp"
#include "exoservo/kinematics/robot_model.hpp"

namespace exoservo::core {
class ConfigNode;
}

namespace exoservo::control {

class TherapyTask;

struct PatientEnvelope {
  bool set = false;  ///< false: the robot's own workspace and speeds
  core::Vector7 lower = core::Vector7::Constant(-std::numeric_limits<double>::infinity());  ///< rad
  core::Vector7 upper = core::Vector7::Constant(std::numeric_limits<double>::infinity());   ///< rad
  core::Vector7 max_velocity = core::Vector7::Constant(std::numeric_limits<double>::infinity());  ///< rad/s
  /// The hand's (tool's) speed, m/s, through the nominal model: what the patient feels moving.
  double max_hand_speed = std::numeric_limits<double>::infinity();
  std::string source;  ///< the subject file
  int line = 0;
};

/// The loop's part of a subject file: who the patient is and the envelope their therapist set
/// (the body the simulator draws its plant from is sim::load_subject's).
struct Patient {
  std::string name;
  PatientEnvelope envelope;
};
Patient load_patient(const std::string& subject_file);

/// `envelope: {lower_deg: [7], upper_deg: [7], max_velocity_deg_s: [7], max_hand_speed_m_s: v}`
/// (each lower < upper; the speeds optional).
PatientEnvelope parse_envelope(const core::ConfigNode& node);

/// ConfigError naming the subject file, the joint and both values when the envelope reaches
/// beyond the robot's workspace or speeds.
void check_envelope(const PatientEnvelope& envelope, const kinematics::RobotModel& robot);

/// InputError when a joint task's rest posture or reference (sampled every 10 ms) leaves the
/// envelope or moves its joints or the hand faster than it allows, naming the exercise, the joint,
/// the time and the value. Cartesian tasks: the rest and the path's hand speed.
void check_task_within(const PatientEnvelope& envelope, const TherapyTask& task, const kinematics::RobotModel& robot);

}  // namespace exoservo::control
