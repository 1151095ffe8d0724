find_package(CLI11 REQUIRED)
find_package(fmt REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(HTTPLIB REQUIRED IMPORTED_TARGET cpp-httplib)  # Debian builds it as a library

# The command line. Subcommands live in one file each (command_<name>.cpp); everything but main()
# is a library, so that the benchmarks time a replay or a session exactly as the command runs it.
add_library(exoservo_cli STATIC
  src/calibrate_extrinsics.cpp
  src/calibrate_intrinsics.cpp
  src/calibrate_plan.cpp
  src/calibrate_report.cpp
  src/command_calibrate.cpp
  src/command_compare.cpp
  src/command_dataset.cpp
  src/command_detect.cpp
  src/command_faults.cpp
  src/command_fk.cpp
  src/command_lists.cpp
  src/command_model.cpp
  src/command_replay.cpp
  src/command_robot_server.cpp
  src/command_run.cpp
  src/command_sim.cpp
  src/dataset_import.cpp
  src/fault_matrix.cpp
  src/live_camera.cpp
  src/live_pacer.cpp
  src/live_session.cpp
  src/mjpeg_stream.cpp
  src/realtime_setup.cpp
  src/replay_camera_only.cpp
  src/replay_files.cpp
  src/replay_log.cpp
  src/replay_pacer.cpp
  src/replay_session.cpp
  src/robot_firmware.cpp
  src/robot_server.cpp
  src/seed_option.cpp
  src/summary.cpp
  src/server_camera.cpp
)
target_include_directories(exoservo_cli PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(exoservo_cli PUBLIC exoservo::sim exoservo::vision exoservo::datasets exoservo::calibration exoservo::report exoservo::robotlink
                                   PRIVATE CLI11::CLI11 fmt::fmt nlohmann_json::nlohmann_json yaml-cpp PkgConfig::HTTPLIB)
target_compile_definitions(exoservo_cli PRIVATE
  EXOSERVO_SOURCE_CONFIG_DIR="${PROJECT_SOURCE_DIR}/config")
exoservo_warnings(exoservo_cli)
add_executable(exoservo src/main.cpp)
target_link_libraries(exoservo PRIVATE exoservo_cli CLI11::CLI11 fmt::fmt)
exoservo_warnings(exoservo)
install(TARGETS exoservo RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
# CLI11 (2.1, header-only, no compiled mode) costs about 8 s of compilation in every file that
# includes it, and every subcommand does: two unity batches parse it twice instead of eight times
# (this target's build 57 s → 21 s on two cores). The sources stay one file per subcommand.
set_target_properties(exoservo_cli PROPERTIES UNITY_BUILD ${EXOSERVO_UNITY_BUILD} UNITY_BUILD_BATCH_SIZE 6)
# cpp-httplib's header is large and defines much at namespace scope: its one user is built alone.
set_source_files_properties(src/mjpeg_stream.cpp PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON)
