// Where every session is assembled: `sim`, `replay` and `run` hand a request (the exercise, the
// law, the subject, the session file, a calibration, a lens) to load_session, which reads and
// checks every file and returns the loaded session; make_session_tick then builds its one tick.
// The three then differ only in the ports they hand the loop (control::SessionIo).
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "exoservo/adaptive/camera_fusion.hpp"
#include "exoservo/calibration/calibration_file.hpp"
#include "exoservo/control/controller.hpp"
#include "exoservo/control/patient_envelope.hpp"
#include "exoservo/control/session_tick.hpp"
#include "exoservo/control/supervisor.hpp"
#include "exoservo/control/therapy_task.hpp"
#include "exoservo/kinematics/robot_model.hpp"
#include "exoservo/session/session_file.hpp"
#include "exoservo/vision/camera_model.hpp"

namespace exoservo::session {

/// A session as asked for: names of shipped files (exoservo exercises, controllers, subjects) or
/// paths.
struct SessionRequest {
  std::string exercise;
  std::string controller;  ///< "": the task's default (control::default_controller)
  std::string subject = "s1";
  std::string robot = "ets-marse";
  std::string config;       ///< the session file; "": the shipped sim/default.yaml
  std::string calibration;  ///< a calibration file (docs/calibration.md); "": none
  std::string intrinsics;   ///< the tracker's lens; "": the calibration's, else the session file's
};

/// A request's files, every name resolved to its path once (resolve_config_file), before any is
/// read: what a recording keeps copies of.
struct SessionFiles {
  std::string robot;
  std::string exercise;
  std::string controller;  ///< the task's default law when the request names none
  std::string subject;
  std::string session;
  std::string intrinsics;   ///< "": none named
  std::string calibration;  ///< "": none
  /// By role (robot, exercise, controller, subject, session), as meta.yaml's `files` lists them.
  std::vector<std::pair<std::string, std::string>> by_role() const {
    return {{"robot", robot}, {"exercise", exercise}, {"controller", controller}, {"subject", subject},
            {"session", session}};
  }
};

/// Every name of the request resolved (InputError for one that names neither a file nor a shipped
/// entry); the default law is the exercise's space's.
SessionFiles resolve_files(const SessionRequest& request);

/// Everything a session's tick is built from but its law and the camera placement it believes.
struct LoopSetup {
  kinematics::RobotModel robot;  ///< as the robot file describes it (the supervisor's rotor inertia)
  control::NominalModel nominal;  ///< what the loop knows (a calibration's corrections applied)
  control::TherapyTask task;
  control::PatientEnvelope envelope;
  control::SupervisorLimits supervisor;
  adaptive::FusionConfig fusion;
  control::SessionTickConfig tick;
};

/// The one place a session's tick is built: the supervisor on the nominal model with the robot
/// file's rotor inertia and the patient's envelope, the fusion, the estimated kinematics at the
/// believed placement, and `law` (which must follow the task's space: InputError otherwise).
control::SessionTick make_session_tick(const LoopSetup& loop, std::unique_ptr<control::Controller> law,
                                       const core::Isometry3& T_base_cam);

/// The most ticks the loop may run for this setup (its reference, settling and pause budget).
std::int64_t max_ticks(const LoopSetup& loop) noexcept;

struct LoadedSession {
  SessionRequest request;  ///< as asked (names as given)
  SessionFile file;
  LoopSetup loop;
  std::unique_ptr<control::Controller> controller;
  std::string controller_name;
  std::string subject_name;
  std::optional<calibration::CalibrationFile> calibration;  ///< the file's contents, when one was given
  vision::CameraModel lens;  ///< the tracker's
  /// Where the lens came from: "" the session file's intrinsics, else the option that gave it.
  std::string lens_source;
  SessionFiles files;  ///< every file read

  /// The camera placement the loop believes where nothing draws it: the calibration's, else the
  /// session file's.
  const core::Isometry3& T_base_cam() const noexcept {
    return calibration ? calibration->T_base_cam : file.camera.T_base_cam;
  }
};

/// Reads and checks every file of the request before anything is run: the robot, the session
/// file, the calibration (a file for another robot is refused), the exercise (against the
/// subject's envelope), the law (for the task's space), the lens (its image size the session
/// camera's). InputError / ConfigError name the file or the option.
LoadedSession load_session(const SessionRequest& request);

}  // namespace exoservo::session
