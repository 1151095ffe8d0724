find_package(fmt REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
# The work of `exoservo calibrate` (docs/calibration.md): rendered board views, the intrinsics
# from images, the plan, the placement and kinematics from a recorded dataset, and their reports,
# around the solvers of `calibration`.
exoservo_add_module(calibrate
  SOURCES src/calibrate_extrinsics.cpp src/calibrate_intrinsics.cpp src/calibrate_plan.cpp src/calibrate_report.cpp
  PUBLIC_DEPS exoservo::sim exoservo::calibration exoservo::datasets
  PRIVATE_DEPS fmt::fmt nlohmann_json::nlohmann_json)
