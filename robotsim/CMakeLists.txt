find_package(fmt REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(HTTPLIB REQUIRED IMPORTED_TARGET cpp-httplib)  # Debian builds it as a library
# The simulated robot behind the driver protocol (docs/architecture.md): the robot's firmware
# (hold, brake) beside robotlink's endpoint, `robot-server` (the plant of `sim` on the wall clock,
# its rendered camera served as MJPEG), and the fault matrix (sim sessions whose plant sits behind
# the protocol, the cases read from config/faults/).
exoservo_add_module(robotsim
  SOURCES src/fault_matrix.cpp src/mjpeg_stream.cpp src/robot_firmware.cpp src/robot_server.cpp src/server_camera.cpp
  PUBLIC_DEPS exoservo::sim exoservo::robotlink
  PRIVATE_DEPS fmt::fmt nlohmann_json::nlohmann_json PkgConfig::HTTPLIB)
# cpp-httplib's header is large and defines much at namespace scope: its one user is built alone.
set_source_files_properties(src/mjpeg_stream.cpp PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON)
