#include "exoservo/sim/session.hpp"

#include "exoservo/core/error.hpp"
#include "exoservo/session/run_description.hpp"
#include "exoservo/sim/plant.hpp"
#include "exoservo/sim/simulated_world.hpp"

namespace exoservo::sim {

kinematics::RobotModel true_model(const SessionSetup& setup) {
  return perturb_kinematics(make_true_model(setup.loop.robot, setup.subject, setup.plant, setup.seed), setup.uncertainty,
                            setup.seed);
}

core::Isometry3 nominal_calibration(const SessionSetup& setup) {
  if (setup.calibrated_T_base_cam) {
    return *setup.calibrated_T_base_cam;
  }
  return miscalibrate(setup.camera.T_base_cam, setup.uncertainty, setup.seed);
}

SessionResult run_session(const SessionSetup& setup, std::unique_ptr<control::Controller> controller,
                          const control::Progress& progress, const SessionTaps& taps) {
  SessionResult result;
  result.true_model = true_model(setup);
  result.T_base_cam_true = setup.camera.T_base_cam;
  result.T_base_cam_nominal = nominal_calibration(setup);

  const session::LoopSetup& loop = setup.loop;
  const double dt = loop.tick.dt;
  control::SessionTick tick = session::make_session_tick(loop, std::move(controller), result.T_base_cam_nominal);
  const std::int64_t max_ticks = session::max_ticks(loop);

  // The camera as it really is: its focal length differs from what the intrinsics file says.
  CameraRigConfig rig = setup.camera;
  rig.camera.fx *= 1.0 + setup.uncertainty.camera_scale;
  rig.camera.fy *= 1.0 + setup.uncertainty.camera_scale;
  // The tracker's intrinsics: the file's, or a calibration's. The ideal camera's depths scale as
  // the tracker's focal length to the true one.
  const vision::CameraModel& tracker_camera = setup.tracker_intrinsics ? *setup.tracker_intrinsics : setup.camera.camera;
  SimulatedWorld world({result.true_model, result.T_base_cam_true.inverse(), loop.task.is_cartesian(),
                        result.T_base_cam_nominal.inverse().linear()},
                       setup.plant,
                       setup.subject, dt, loop.task.rest(), rig, tracker_camera,
                       setup.tracker_intrinsics ? tracker_camera.fx / rig.camera.fx : 1.0 / (1.0 + setup.uncertainty.camera_scale),
                       setup.seed, static_cast<std::size_t>(max_ticks));
  world.set_truth_sink(taps.truth);
  world.set_frame_sink(taps.frames);
  result.log.reserve(static_cast<std::size_t>(max_ticks));
  control::TeeRecorder recorder(result.log, taps.recorder);
  world.set_link(taps.link);
  core::RobotDriver& driver = taps.link ? taps.link->attach(world.plant(), world.clock()) : world.plant();
  result.loop =
      control::run_session_loop(tick, {world.clock(), driver, world.mailbox(), recorder, world}, max_ticks, progress);

  result.truth = world.take_truth();
  result.info = session::describe_run(loop, setup.subject.name, tick, result.loop, setup.camera.mode != CameraMode::kOff);
  const control::PhaseMachine& phases = tick.phases();
  result.finished = session::path_finished(tick, result.loop);
  result.camera_lost = phases.phase() == control::SessionPhase::kHolding;
  result.exercise_start = phases.exercise_start();
  if (result.exercise_start >= 0.0) {
    for (const auto& [a, b] : loop.task.moves()) {
      result.moves.emplace_back(result.exercise_start + a, result.exercise_start + b);
    }
  }
  const control::SafetySupervisor& supervisor = tick.supervisor();
  result.stopped = supervisor.stopped();
  for (std::size_t i = 0; i < supervisor.event_count(); ++i) {
    result.events.push_back(supervisor.event(i));
  }
  for (std::size_t i = 0; i < tick.fusion().event_count(); ++i) {
    result.fusion_events.push_back(tick.fusion().event(i));
  }
  result.camera_frames = world.camera().frames();
  result.camera_detections = world.camera().detections();
  result.camera_status_counts = world.camera().status_counts();
  result.camera_latency_ms = world.camera().latencies_ms();
  result.mailbox_dropped = world.mailbox().dropped();
  return result;
}

}  // namespace exoservo::sim
