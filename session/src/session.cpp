#include "exoservo/session/session.hpp"

#include <future>

#include "exoservo/control/controller_file.hpp"
#include "exoservo/control/loop_config.hpp"
#include "exoservo/core/error.hpp"
#include "exoservo/kinematics/robot_file.hpp"
#include "exoservo/session/config_paths.hpp"
#include "exoservo/vision/camera_file.hpp"

namespace exoservo::session {

control::SessionTick make_session_tick(const LoopSetup& loop, std::unique_ptr<control::Controller> law,
                                       const core::Isometry3& T_base_cam) {
  return control::SessionTick(
      loop.task, std::move(law),
      control::SafetySupervisor(kinematics::with_armature_of(loop.nominal.model, loop.robot), loop.supervisor,
                                loop.envelope),
      adaptive::CameraFusion(loop.fusion), adaptive::EstimatedKinematics(loop.nominal.model, T_base_cam.inverse()),
      loop.tick);
}

std::int64_t max_ticks(const LoopSetup& loop) noexcept {
  return control::session_max_ticks(loop.task, loop.tick, loop.supervisor);
}

SessionFiles resolve_files(const SessionRequest& request) {
  SessionFiles f;
  f.robot = resolve_config_file("robots", request.robot);
  f.exercise = resolve_config_file("exercises", request.exercise);
  f.subject = resolve_config_file("subjects", request.subject);
  f.session = request.config.empty() ? resolve_config_file("sim", "default") : request.config;
  f.controller = resolve_config_file("controllers", request.controller.empty()
                                                        ? control::default_controller(control::exercise_space(f.exercise))
                                                        : request.controller);
  f.intrinsics = request.intrinsics.empty() ? "" : resolve_config_file("cameras", request.intrinsics);
  f.calibration = request.calibration;
  return f;
}

namespace {

// The tracker's lens: --intrinsics, else the calibration's (the lens its placement is right for),
// else the session file's; one of another image size than the session's camera is refused.
void choose_lens(const SessionRequest& request, LoadedSession& s) {
  if (!s.files.intrinsics.empty()) {
    s.lens = vision::load_camera(s.files.intrinsics);
    s.lens_source = "--intrinsics " + request.intrinsics;
  } else if (s.calibration && s.calibration->camera) {
    s.lens = *s.calibration->camera;
    s.lens_source = "--calibration " + request.calibration + " (its camera)";
  } else {
    s.lens = s.file.camera.intrinsics;
    return;
  }
  const vision::CameraModel& session = s.file.camera.intrinsics;
  if (s.lens.width != session.width || s.lens.height != session.height) {
    throw InputError(s.lens_source + ": a " + std::to_string(s.lens.width) + "×" + std::to_string(s.lens.height) +
                     " camera, the session's is " + std::to_string(session.width) + "×" +
                     std::to_string(session.height));
  }
}

}  // namespace

LoadedSession load_session(const SessionRequest& request) {
  LoadedSession s;
  s.request = request;
  s.files = resolve_files(request);
  const SessionFiles& files = s.files;
  s.loop.robot = kinematics::load_robot_model(files.robot);
  const kinematics::RobotModel& robot = s.loop.robot;
  // The exercise loads on a thread of its own (a Cartesian path's reachability check is a third
  // of the setup) while this one reads the rest; its errors come after theirs.
  std::future<control::TherapyTask> task = std::async(
      std::launch::async, [&files, &robot] { return control::load_therapy_task(files.exercise, robot); });
  s.file = load_session_file(files.session);
  s.loop.nominal = control::make_nominal_model(robot, s.file.loop.nominal);
  if (!files.calibration.empty()) {
    s.calibration = calibration::load_calibration_file(files.calibration);
    calibration::check_robot(*s.calibration, robot, files.calibration);
    s.loop.nominal.model = calibration::apply_corrections(s.loop.nominal.model, *s.calibration);
  }
  const control::Patient patient = control::load_patient(files.subject);
  s.subject_name = patient.name;
  s.loop.envelope = patient.envelope;
  control::check_envelope(s.loop.envelope, robot);
  choose_lens(request, s);
  s.loop.task = task.get();
  control::check_task_within(s.loop.envelope, s.loop.task, robot);
  s.loop.supervisor = s.file.loop.supervisor;
  s.loop.fusion = s.file.loop.fusion;
  s.loop.tick = control::session_tick_config(s.file.loop, robot, s.loop.nominal.model);
  s.controller = control::load_controller(files.controller, s.loop.nominal, s.loop.task, robot, s.file.loop.dt);
  s.controller_name = s.controller->name();
  return s;
}

}  // namespace exoservo::session
