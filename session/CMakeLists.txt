find_package(fmt REQUIRED)
# Where a session is assembled (docs/architecture.md): the request's files read and checked, the
# loaded session, its one tick. sim, replay and run sit on it; nothing of the simulator is here.
exoservo_add_module(session
  SOURCES src/config_paths.cpp src/progress_bar.cpp src/recording.cpp src/run_description.cpp src/session.cpp src/session_file.cpp
  PUBLIC_DEPS exoservo::control exoservo::calibration exoservo::vision exoservo::datasets exoservo::report
  PRIVATE_DEPS fmt::fmt)
target_compile_definitions(exoservo_session PRIVATE EXOSERVO_SOURCE_CONFIG_DIR="${PROJECT_SOURCE_DIR}/config")
