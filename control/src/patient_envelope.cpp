#include "exoservo/control/patient_envelope.hpp"

#include <fmt/core.h>

#include <cmath>

#include "exoservo/control/therapy_task.hpp"
#include "exoservo/core/config_node.hpp"
#include "exoservo/core/error.hpp"
#include "exoservo/kinematics/forward_kinematics.hpp"
#include "exoservo/kinematics/jacobian.hpp"

namespace exoservo::control {

PatientEnvelope parse_envelope(const core::ConfigNode& node) {
  node.allow_only({"lower_deg", "upper_deg", "max_velocity_deg_s", "max_hand_speed_m_s"});
  PatientEnvelope e;
  e.set = true;
  e.source = node.file();
  e.line = node.line();
  e.lower = node.at("lower_deg").as_vector7_in(-360.0, 360.0) * (core::kPi / 180.0);
  e.upper = node.at("upper_deg").as_vector7_in(-360.0, 360.0) * (core::kPi / 180.0);
  for (int j = 0; j < core::kDof; ++j) {
    if (!(e.lower[j] < e.upper[j])) {
      node.at("upper_deg").fail(fmt::format("joint {}: upper {:.1f}° is not above lower {:.1f}°", j + 1,
                                            core::rad_to_deg(e.upper[j]), core::rad_to_deg(e.lower[j])));
    }
  }
  if (const auto v = node.find("max_velocity_deg_s")) {
    e.max_velocity = v->as_vector7_in(1.0, 1000.0) * (core::kPi / 180.0);
  }
  if (const auto v = node.find("max_hand_speed_m_s")) {
    e.max_hand_speed = v->as_double_in(0.01, 5.0);
  }
  return e;
}

void check_envelope(const PatientEnvelope& e, const kinematics::RobotModel& robot) {
  if (!e.set) return;
  for (int j = 0; j < core::kDof; ++j) {
    const kinematics::Joint& joint = robot.joints[static_cast<std::size_t>(j)];
    const auto fail = [&](const char* key, double value, const std::string& problem) {
      throw ConfigError(e.source, e.line, std::string("envelope.") + key, fmt::format("{:.1f}", value),
                        fmt::format("joint {} ({}): {} ({})", j + 1, joint.name, problem,
                                    robot.source.empty() ? robot.name : robot.source));
    };
    if (e.lower[j] < joint.limits.lower) {
      fail("lower_deg", core::rad_to_deg(e.lower[j]),
           fmt::format("below the robot's workspace, which starts at {:.1f}°", core::rad_to_deg(joint.limits.lower)));
    }
    if (e.upper[j] > joint.limits.upper) {
      fail("upper_deg", core::rad_to_deg(e.upper[j]),
           fmt::format("beyond the robot's workspace, which ends at {:.1f}°", core::rad_to_deg(joint.limits.upper)));
    }
    if (e.max_velocity[j] > joint.limits.max_velocity && std::isfinite(e.max_velocity[j])) {
      fail("max_velocity_deg_s", core::rad_to_deg(e.max_velocity[j]),
           fmt::format("faster than the robot's {:.1f}°/s", core::rad_to_deg(joint.limits.max_velocity)));
    }
  }
}

void check_task_within(const PatientEnvelope& e, const TherapyTask& task, const kinematics::RobotModel& robot) {
  if (!e.set) return;
  const auto check = [&](const core::Vector7& q, double t) {
    for (int j = 0; j < core::kDof; ++j) {
      if (q[j] < e.lower[j] - 1e-9 || q[j] > e.upper[j] + 1e-9) {
        throw InputError(fmt::format(
            "exercise {}: joint {} ({}) reaches {:.1f}° at t = {:.2f} s, outside the patient's envelope [{:.1f}°, "
            "{:.1f}°] ({})",
            task.name(), j + 1, robot.joints[static_cast<std::size_t>(j)].name, core::rad_to_deg(q[j]), t,
            core::rad_to_deg(e.lower[j]), core::rad_to_deg(e.upper[j]), e.source));
      }
    }
  };
  const auto check_hand = [&](double speed, double t) {
    if (speed > e.max_hand_speed + 1e-9) {
      throw InputError(fmt::format("exercise {}: the hand moves at {:.3f} m/s at t = {:.2f} s, faster than the "
                                   "patient's envelope allows ({:.3f} m/s, {})",
                                   task.name(), speed, t, e.max_hand_speed, e.source));
    }
  };
  check(task.rest(), 0.0);
  if (task.is_cartesian()) {
    // The path's postures are the law's to choose (the supervisor keeps them in); its speed is set.
    for (double t = 0.0; t <= task.duration(); t += 0.01) {
      check_hand(task.path_sample(t).dq.norm(), t);
    }
    return;
  }
  kinematics::Frames frames;
  for (double t = 0.0; t <= task.duration(); t += 0.01) {
    const TrajectorySample s = task.joint_sample(t);
    check(s.q, t);
    kinematics::forward_kinematics(robot, s.q, frames);
    check_hand((kinematics::tool_jacobian(frames).topRows<3>() * s.dq).norm(), t);
    for (int j = 0; j < core::kDof; ++j) {
      if (std::abs(s.dq[j]) > e.max_velocity[j] + 1e-9) {
        throw InputError(fmt::format("exercise {}: joint {} ({}) moves at {:.1f}°/s at t = {:.2f} s, faster than the "
                                     "patient's envelope allows ({:.1f}°/s, {})",
                                     task.name(), j + 1, robot.joints[static_cast<std::size_t>(j)].name,
                                     core::rad_to_deg(std::abs(s.dq[j])), t, core::rad_to_deg(e.max_velocity[j]),
                                     e.source));
      }
    }
  }
}

Patient load_patient(const std::string& subject_file) {
  const core::ConfigNode root = core::ConfigNode::load_file(subject_file);
  // The subject file's keys, all of them (the body is the simulator's, sim::parse_subject): a
  // misspelt `envelope` must be refused here too, or a live session would run without it.
  root.allow_only({"name", "description", "age_years", "height_m", "mass_kg", "passive", "spasticity", "envelope"});
  Patient patient;
  patient.name = root.at("name").as_string();
  if (const auto envelope = root.find("envelope")) {
    patient.envelope = parse_envelope(*envelope);
  }
  return patient;
}

}  // namespace exoservo::control
