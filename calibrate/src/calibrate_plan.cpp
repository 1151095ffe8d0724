#include "exoservo/calibrate/calibrate_plan.hpp"

#include <fmt/core.h>

#include <unistd.h>

#include <cmath>
#include <filesystem>

#include "exoservo/session/config_paths.hpp"
#include "exoservo/calibration/plan.hpp"
#include "exoservo/control/exercise.hpp"
#include "exoservo/core/error.hpp"
#include "exoservo/kinematics/robot_file.hpp"
#include "exoservo/report/output_files.hpp"
#include "exoservo/core/number_list.hpp"
#include "exoservo/session/session_file.hpp"

namespace exoservo::calibrate {

std::string run_calibrate_plan(const PlanRequest& request) {
  namespace fs = std::filesystem;
  const fs::path out(request.out);
  if (out.extension() != ".yaml" && out.extension() != ".yml") {
    throw InputError("--out " + request.out + ": expected a .yaml exercise file");
  }
  if (fs::exists(out)) {
    throw InputError("--out: " + request.out + " exists; remove it or choose another name (nothing was overwritten)");
  }
  if (!(request.dwell_s >= 0.2 && request.dwell_s <= 10.0)) {
    throw InputError("--dwell-s: expected 0.2 to 10 s (the camera needs still frames), got " + std::to_string(request.dwell_s));
  }
  if (!(request.max_velocity_deg_s > 0.0 && request.max_velocity_deg_s <= 100.0)) {
    throw InputError("--max-velocity-deg-s: expected (0, 100] °/s, got " + std::to_string(request.max_velocity_deg_s));
  }
  const kinematics::RobotModel robot = kinematics::load_robot_model(session::resolve_config_file("robots", request.robot));
  const session::SessionFile config =
      session::load_session_file(request.config.empty() ? session::resolve_config_file("sim", "default") : request.config);
  const control::NominalModel nominal = control::make_nominal_model(robot, config.loop.nominal);
  const std::vector<double> rest_values = core::parse_number_list("--rest-deg", request.rest_deg);
  if (rest_values.size() != static_cast<std::size_t>(core::kDof)) {
    throw InputError("--rest-deg: expected 7 joint angles in degrees, got " + std::to_string(rest_values.size()));
  }
  core::Vector7 rest;
  for (int j = 0; j < core::kDof; ++j) {
    rest[j] = core::deg_to_rad(rest_values[static_cast<std::size_t>(j)]);
  }
  calibration::PlanOptions options;
  options.poses = request.poses;
  options.seed = request.seed;
  options.torque_fraction = request.torque_fraction;
  const calibration::CalibrationPlan plan = calibration::plan_calibration(
      nominal.model, config.camera.intrinsics, config.camera.bundle, config.camera.T_base_cam.inverse(), rest, options);
  const std::string name = out.stem().string();
  const std::string yaml =
      calibration::plan_exercise_yaml(plan, robot, rest, name, request.dwell_s, request.max_velocity_deg_s);
  // Checked by the exercise loader before it is written: a plan that sim or run would refuse is
  // never left behind.
  const std::string check =
      (fs::temp_directory_path() / ("exoservo-plan-check-" + std::to_string(::getpid()) + ".yaml")).string();
  report::write_file_atomically(check, yaml);
  try {
    control::load_exercise(check, robot);
  } catch (...) {
    fs::remove(check);
    throw;
  }
  fs::remove(check);
  report::write_file_atomically(request.out, yaml);
  const double duration = control::exercise_trajectory(control::load_exercise(request.out, robot)).duration();
  return fmt::format(
      "calibration plan: {} poses of {} candidates that show the cuff to the camera → {}\n"
      "  of {} random postures, {} left out: the arm's weight there asks a joint for more than {:.0f} % of its "
      "rating\n"
      "  {:.0f} s at ≤ {:.0f}°/s with {:.1f} s dwells; information log det {:.1f} (mm, mrad); weakest direction "
      "σ {:.3g} per px of corner noise and frame\n"
      "  record it: exoservo sim --exercise {} --controller ctc --record DATASET; then exoservo calibrate extrinsics "
      "DATASET --kinematics --out calibration.yaml\n",
      plan.poses.size(), plan.candidates_visible, request.out, options.candidates, plan.candidates_too_heavy,
      100.0 * options.torque_fraction, duration, request.max_velocity_deg_s, request.dwell_s,
      plan.log_det, plan.weakest_sigma_ratio, request.out);
}

}  // namespace exoservo::calibrate
