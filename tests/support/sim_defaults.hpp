// The default simulation session of config/sim/default.yaml, built in code for the tests and the
// benchmarks (the CLI reads the file; tests/apps checks that the two agree by running it).
#pragma once

#include <memory>
#include <string>

#include "exoservo/control/controller_file.hpp"
#include "exoservo/core/config_node.hpp"
#include "exoservo/core/types.hpp"
#include "exoservo/kinematics/anthropometrics.hpp"
#include "exoservo/sim/session.hpp"
#include "exoservo/vision/camera_file.hpp"
#include "exoservo/vision/simulated_camera.hpp"
#include "exoservo/vision/tag_bundle.hpp"
#include "exoservo/vision/tag_tracker.hpp"
#include "models.hpp"

namespace exoservo::testing {

inline sim::PlantConfig default_plant() {
  sim::PlantConfig c;
  c.coulomb << 1.5, 1.5, 0.8, 0.8, 0.4, 0.2, 0.2;
  c.viscous << 0.4, 0.4, 0.2, 0.2, 0.1, 0.05, 0.05;
  c.encoder_counts_per_rev << 8640, 8640, 7680, 7680, 4800, 3072, 3072;
  c.velocity_filter_hz = 20;
  // The less friendly plant (issue 14, item 7): homing, machining, the cuff on soft tissue and the
  // harmonic drives' compliance.
  c.encoder_zero_offset = core::deg_to_rad(0.3);
  c.twist_error = core::deg_to_rad(0.2);
  c.cuff = true;
  c.transmission = true;
  c.transmission_stiffness << 31900, 31900, 10000, 10000, 5600, 2700, 2700;
  c.transmission_lost_motion = core::deg_to_rad(1.0 / 60.0);
  c.transmission_damping_ratio = 0.05;
  return c;
}

/// A plant with every difference from the model switched off, for checks against the model.
inline sim::PlantConfig ideal_plant() {
  sim::PlantConfig c;
  c.full_inertia = true;
  c.mass_perturbation = 0.0;
  c.com_perturbation_m = 0.0;
  c.subject_arm = false;
  c.torque_saturation = false;
  c.command_delay_ticks = 0;
  c.actuator_time_constant = 0.0;
  c.human_passive = false;
  c.spasticity = false;
  c.ideal_velocity = true;
  return c;
}

/// Diagonal inertias, no rotor inertia, an average arm (177 cm, 81 kg), two-thirds friction.
inline control::NominalModel default_nominal(const kinematics::RobotModel& robot) {
  control::NominalModel n;
  n.model = kinematics::with_subject_arm(kinematics::with_diagonal_inertias(robot), kinematics::arm_segments(1.77, 81));
  for (auto& j : n.model.joints) {
    j.armature = 0.0;
  }
  n.coulomb << 1.0, 1.0, 0.5, 0.5, 0.3, 0.15, 0.15;
  n.coulomb_smoothing = core::deg_to_rad(1.0);  // nominal.coulomb_smoothing_deg_s
  return n;
}

/// A session on the shipped files: the Kinect above the hand, the hand cuff, the default
/// uncertainty (camera scale 0.5 %) for a Cartesian exercise and none for a joint one, fusion and
/// supervisor limits.
inline sim::SessionSetup session_setup(const std::string& exercise, const std::string& subject, sim::CameraMode mode) {
  sim::SessionSetup s;
  s.loop.robot = shipped_robot();
  s.subject = sim::load_subject(shipped_file("subjects", subject));
  s.plant = default_plant();
  s.loop.envelope = s.subject.envelope;
  s.loop.nominal = default_nominal(s.loop.robot);
  s.loop.task = control::load_therapy_task(shipped_file("exercises", exercise), s.loop.robot);
  const bool cartesian = s.loop.task.is_cartesian();
  s.uncertainty.camera_scale = 0.005;
  if (!cartesian) {
    s.uncertainty = sim::KinematicUncertainty::none();
  }
  s.camera.mode = mode;
  s.camera.camera = vision::load_camera(shipped_file("cameras", "kinect-v1"));
  s.camera.bundle = vision::load_bundle(shipped_file("bundles", "hand-cuff"));
  const core::ConfigNode simulated = core::ConfigNode::load_file(shipped_file("vision", "simulated-kinect"));
  s.camera.simulated = vision::parse_simulated_camera_config(simulated.at("simulated_camera"));
  s.camera.detector = vision::load_detector_config(shipped_file("vision", "default"));
  s.camera.T_base_cam =
      vision::look_at(core::Vector3(0.45, 0.25, -0.55), core::Vector3(0.30, 0.17, 0.40), core::Vector3::UnitX());
  s.loop.tick.observer.bandwidth_hz = 8.0;  // config/sim/default.yaml's loop.observer_bandwidth_hz
  s.loop.tick.observer.rotor_inertia = kinematics::armature_of(s.loop.robot);  // the nominal model has none
  s.loop.tick.observer.coulomb = default_nominal(s.loop.robot).coulomb;
  s.loop.tick.observer.coulomb_smoothing = default_nominal(s.loop.robot).coulomb_smoothing;
  return s;
}

/// The shipped controller file `name` for this setup's task. `null_space_gain` < 0 keeps the
/// file's k_n (Cartesian laws only).
inline std::unique_ptr<control::Controller> controller_for(const sim::SessionSetup& s, const std::string& name,
                                                           double null_space_gain = -1.0) {
  const control::NominalModel nominal = default_nominal(s.loop.robot);
  const std::string path = shipped_file("controllers", name);
  if (null_space_gain < 0.0 || !s.loop.task.is_cartesian()) {
    return control::load_controller(path, nominal, s.loop.task, s.loop.robot, s.loop.tick.dt);
  }
  control::AdaptiveTdeFile file = control::load_adaptive_tde_file(path);
  file.gains.null_space_gain = null_space_gain;
  return std::make_unique<control::AdaptiveTdeController>(
      nominal, control::adaptive_tde_config(file, nominal, s.loop.robot, s.loop.task.cartesian_task(), s.loop.task.rest(), s.loop.tick.dt));
}

/// A Cartesian exercise file with its repetitions changed.
inline control::TherapyTask cartesian_task(const std::string& exercise, int repetitions = -1,
                                           control::CartesianTask kind = control::CartesianTask::kPosition,
                                           bool override_kind = false) {
  control::CartesianExercise e = control::load_cartesian_exercise(shipped_file("exercises", exercise), shipped_robot());
  if (repetitions > 0) {
    e.repetitions = repetitions;
  }
  if (override_kind) {
    e.task = kind;
  }
  return control::TherapyTask::cartesian(e);
}

}  // namespace exoservo::testing
