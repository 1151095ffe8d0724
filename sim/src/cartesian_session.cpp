#include "exoservo/sim/cartesian_session.hpp"

#include <chrono>
#include <cmath>
#include <random>

#include "exoservo/core/clock.hpp"
#include "exoservo/core/config_node.hpp"
#include "exoservo/kinematics/forward_kinematics.hpp"
#include "exoservo/kinematics/regressor.hpp"
#include "exoservo/kinematics/swivel_angle.hpp"
#include "exoservo/sim/plant.hpp"

namespace exoservo::sim {

KinematicUncertainty parse_uncertainty(const core::ConfigNode& node) {
  node.allow_only({"length_fraction", "tool_fraction", "camera_rotation_deg", "camera_translation_m", "camera_scale"});
  KinematicUncertainty u;
  u.length_fraction = node.at("length_fraction").as_double_in(0.0, 0.5);
  u.tool_fraction = node.at("tool_fraction").as_double_in(0.0, 0.5);
  u.camera_rotation_deg = node.at("camera_rotation_deg").as_double_in(0.0, 10.0);
  u.camera_translation_m = node.at("camera_translation_m").as_double_in(0.0, 0.1);
  u.camera_scale = node.at("camera_scale").as_double_in(-0.2, 0.2);
  return u;
}

kinematics::RobotModel perturb_kinematics(const kinematics::RobotModel& model, const KinematicUncertainty& u,
                                          std::uint64_t seed) {
  std::mt19937_64 rng(seed ^ 0x6b696e656dULL);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  kinematics::Vector5 gamma = kinematics::kinematic_parameters(model);
  gamma[kinematics::kUpperArm] *= 1.0 + u.length_fraction * unit(rng);
  gamma[kinematics::kForearm] *= 1.0 + u.length_fraction * unit(rng);
  const double tool_length = gamma.tail<3>().norm();
  for (int i = 0; i < 3; ++i) {
    gamma[kinematics::kToolX + i] += u.tool_fraction * tool_length * unit(rng);
  }
  return kinematics::with_kinematic_parameters(model, gamma);
}

core::Isometry3 miscalibrate(const core::Isometry3& T_base_cam, const KinematicUncertainty& u, std::uint64_t seed) {
  std::mt19937_64 rng(seed ^ 0x63616c6962ULL);
  std::normal_distribution<double> n(0.0, 1.0);
  const core::Vector3 axis = core::Vector3(n(rng), n(rng), n(rng)).normalized();
  const core::Vector3 shift = core::Vector3(n(rng), n(rng), n(rng)).normalized();
  core::Isometry3 error = core::Isometry3::Identity();
  error.linear() = Eigen::AngleAxisd(core::deg_to_rad(u.camera_rotation_deg), axis).toRotationMatrix();
  error.translation() = u.camera_translation_m * shift;
  return T_base_cam * error;
}

CartesianSessionResult run_cartesian_session(const CartesianSessionSetup& setup,
                                             std::unique_ptr<control::CartesianController> controller,
                                             const core::Isometry3& T_base_cam_nominal, const Progress& progress) {
  CartesianSessionResult result;
  result.true_model = perturb_kinematics(make_true_model(setup.robot, setup.subject, setup.plant, setup.seed),
                                         setup.uncertainty, setup.seed);
  result.T_base_cam_true = setup.camera.T_base_cam;
  result.T_base_cam_nominal = T_base_cam_nominal;
  SimulatedExoskeleton plant(result.true_model, setup.plant, setup.subject, setup.dt, setup.exercise.rest, setup.seed);

  // The camera as it really is: its focal length differs from what the intrinsics file says.
  CameraRigConfig rig_config = setup.camera;
  rig_config.camera.fx *= 1.0 + setup.uncertainty.camera_scale;
  rig_config.camera.fy *= 1.0 + setup.uncertainty.camera_scale;
  CameraRig camera(rig_config, setup.seed);
  if (rig_config.mode == CameraMode::kRendered) {
    // The tracker measures with the file's intrinsics (the rig's renderer uses the true ones).
    camera.use_tracker_intrinsics(setup.camera.camera);
  } else {
    camera.set_ideal_scale(1.0 / (1.0 + setup.uncertainty.camera_scale));
  }

  control::CartesianTickConfig tick_config = setup.tick;
  tick_config.dt = setup.dt;
  tick_config.T_cam_base = T_base_cam_nominal.inverse();
  control::CartesianController* controller_view = controller.get();
  control::CartesianTherapyTick tick(setup.exercise, std::move(controller),
                                     control::SafetySupervisor(setup.nominal_model, setup.supervisor),
                                     adaptive::CameraFusion(setup.fusion), setup.nominal_model, tick_config);

  const double max_duration = tick.path().duration() + 2.0 * tick_config.settle_time + 5.0;
  const auto ticks = static_cast<std::int64_t>(std::ceil(max_duration / setup.dt));
  result.log.reserve(static_cast<std::size_t>(ticks));
  result.tick_us.reserve(static_cast<std::size_t>(ticks));
  const std::int64_t report_every = std::max<std::int64_t>(1, ticks / 200);
  const core::Isometry3 T_cam_base_true = result.T_base_cam_true.inverse();

  core::VirtualClock clock(setup.dt);
  kinematics::Frames frames;
  core::TickSample sample;
  const auto wall_start = std::chrono::steady_clock::now();
  for (std::int64_t k = 0; k < ticks; ++k) {
    const double t = clock.now();
    const Vector7 q_true = plant.true_position();
    const Vector7 dq_true = plant.true_velocity();
    kinematics::forward_kinematics(result.true_model, q_true, frames);
    const core::Isometry3 T_base_ee_true = frames.T_base_tool;
    // The camera exposes at the true pose, with the loop's own prediction as the tracker's prior.
    camera.tick(t, T_base_ee_true, controller_view->predicted_pose(plant.read().q));
    if (const auto m = camera.take_arrived(t)) {
      tick.offer(t, *m);
    }
    const auto t0 = std::chrono::steady_clock::now();
    tick(t, plant, sample);
    const auto t1 = std::chrono::steady_clock::now();
    plant.advance();
    sample.q_true = q_true;
    sample.dq_true = dq_true;
    sample.tau_joint = plant.joint_torque();
    sample.x_true = T_cam_base_true * T_base_ee_true.translation();  // true pose, true camera frame
    sample.orientation_error_rad =
        Eigen::AngleAxisd(T_cam_base_true.linear() * T_base_ee_true.linear() * sample.R_ref.transpose()).angle();
    sample.swivel_rad = kinematics::swivel_angle(frames, result.true_model.gravity);
    result.log.push(sample);
    result.tick_us.push_back(std::chrono::duration<double, std::micro>(t1 - t0).count());
    clock.advance();
    if (progress && k % report_every == 0) {
      progress(static_cast<double>(k) / static_cast<double>(ticks));
    }
    if (tick.finished(t) || (tick.phase() == control::CartesianPhase::kHolding && t - tick.exercise_start() > 2.0)) {
      break;
    }
  }
  result.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  if (progress) {
    progress(1.0);
  }
  result.finished = tick.finished(clock.now() - setup.dt);
  result.camera_lost = tick.phase() == control::CartesianPhase::kHolding;
  result.exercise_start = tick.exercise_start();
  for (const auto& [a, b] : tick.path().moves()) {
    result.moves.emplace_back(result.exercise_start + a, result.exercise_start + b);
  }
  const control::SafetySupervisor& supervisor = tick.supervisor();
  result.stopped = supervisor.stopped();
  for (std::size_t i = 0; i < supervisor.event_count(); ++i) {
    result.events.push_back(supervisor.event(i));
  }
  for (std::size_t i = 0; i < tick.fusion().event_count(); ++i) {
    result.fusion_events.push_back(tick.fusion().event(i));
  }
  result.camera_frames = camera.frames();
  result.camera_detections = camera.detections();
  result.camera_status_counts = camera.status_counts();
  result.camera_latency_ms = camera.latencies_ms();
  return result;
}

}  // namespace exoservo::sim
