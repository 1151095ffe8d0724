// exoservo calibrate plan: the joint-space exercise whose dwells make the extrinsics and the
// kinematics observable (docs/calibration.md).
#pragma once

#include <cstdint>
#include <string>

namespace exoservo::calibrate {

struct PlanRequest {
  int poses = 20;
  std::string config;  ///< session file (its camera placement, intrinsics, bundle); "": sim/default.yaml
  std::string robot = "ets-marse";
  std::string rest_deg = "30,20,0,90,0,-5,0";
  double dwell_s = 1.0;
  double max_velocity_deg_s = 30.0;
  /// each pose's gravity torque (nominal model, average arm) within this fraction of the ratings
  double torque_fraction = 0.7;
  std::uint64_t seed = 1;
  std::string out;  ///< the exercise file (.yaml), must not exist
};

std::string run_calibrate_plan(const PlanRequest& request);

}  // namespace exoservo::calibrate
