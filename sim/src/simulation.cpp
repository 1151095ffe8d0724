#include "exoservo/sim/simulation.hpp"

#include <chrono>
#include <cmath>

#include "exoservo/control/therapy_tick.hpp"
#include "exoservo/core/clock.hpp"
#include "exoservo/kinematics/forward_kinematics.hpp"
#include "exoservo/sim/plant.hpp"

namespace exoservo::sim {

SessionResult run_joint_session(const SessionSetup& setup, std::unique_ptr<control::JointController> controller,
                                const Progress& progress) {
  SessionResult result;
  result.true_model = make_true_model(setup.robot, setup.subject, setup.plant, setup.seed);
  SimulatedExoskeleton plant(result.true_model, setup.plant, setup.subject, setup.dt, setup.exercise.rest, setup.seed);
  control::JointTherapyTick tick(control::exercise_trajectory(setup.exercise), std::move(controller),
                                 control::SafetySupervisor(setup.nominal_model, setup.supervisor), setup.dt);

  const double duration = tick.reference().duration() + setup.settle_time;
  const auto ticks = static_cast<std::int64_t>(std::ceil(duration / setup.dt)) + 1;
  result.log.reserve(static_cast<std::size_t>(ticks));
  result.tick_us.reserve(static_cast<std::size_t>(ticks));
  const std::int64_t report_every = std::max<std::int64_t>(1, ticks / 200);

  CameraRig camera(setup.camera, setup.seed);
  const bool has_camera = setup.camera.mode != CameraMode::kOff;
  const core::Isometry3 T_cam_base_nominal = setup.T_base_cam_nominal.inverse();
  core::Vector3 x_camera = core::Vector3::Zero();  // the camera's last word on the tool position
  bool camera_seen = false;
  core::VirtualClock clock(setup.dt);
  const auto wall_start = std::chrono::steady_clock::now();
  core::TickSample sample;
  kinematics::Frames frames;
  const auto tool = [&frames](const kinematics::RobotModel& model, const Vector7& q) {
    kinematics::forward_kinematics(model, q, frames);
    return core::Vector3(frames.T_base_tool.translation());
  };
  for (std::int64_t k = 0; k < ticks; ++k) {
    const double t = clock.now();
    const Vector7 q_true = plant.true_position();
    const Vector7 dq_true = plant.true_velocity();
    const auto t0 = std::chrono::steady_clock::now();
    tick(t, plant, sample);
    const auto t1 = std::chrono::steady_clock::now();
    plant.advance();
    sample.q_true = q_true;
    sample.dq_true = dq_true;
    sample.tau_joint = plant.joint_torque();
    // Tool positions: where the reference and the true joints put the real tool, and where the
    // loop believes it is (nominal model at the measured joints).
    sample.x_ref = tool(result.true_model, sample.q_ref);
    sample.x_true = tool(result.true_model, q_true);
    const core::Vector3 x_encoders = tool(setup.nominal_model, sample.q);
    if (has_camera) {
      // The camera exposes at the true pose; the tracker's prior is the loop's own prediction
      // (nominal model at the measured joints, seen through the nominal calibration).
      const core::Isometry3 predicted = T_cam_base_nominal * frames.T_base_tool;
      kinematics::forward_kinematics(result.true_model, q_true, frames);
      camera.tick(t, frames.T_base_tool, predicted);
      if (const auto m = camera.take_arrived(t); m && m->valid()) {
        x_camera = (setup.T_base_cam_nominal * m->T_cam_tag).translation();
        camera_seen = true;
      }
      sample.x_measured = camera_seen ? x_camera : x_encoders;
    } else {
      sample.x_measured = x_encoders;
    }
    result.log.push(sample);
    result.tick_us.push_back(std::chrono::duration<double, std::micro>(t1 - t0).count());
    clock.advance();
    if (progress && k % report_every == 0) {
      progress(static_cast<double>(k) / static_cast<double>(ticks));
    }
  }
  result.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  if (progress) {
    progress(1.0);
  }
  result.camera_frames = camera.frames();
  result.camera_detections = camera.detections();
  result.camera_latency_ms = camera.latencies_ms();
  result.camera_status_counts = camera.status_counts();
  const control::SafetySupervisor& supervisor = tick.supervisor();
  result.stopped = supervisor.stopped();
  for (std::size_t i = 0; i < supervisor.event_count(); ++i) {
    result.events.push_back(supervisor.event(i));
  }
  return result;
}

}  // namespace exoservo::sim
