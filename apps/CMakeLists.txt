find_package(CLI11 REQUIRED)
find_package(fmt REQUIRED)
find_package(nlohmann_json 3 REQUIRED)

# The command line. Subcommands live in one file each (command_<name>.cpp); everything but main()
# is a library, so that the benchmarks time a replay or a session exactly as the command runs it.
add_library(exoservo_cli STATIC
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
  src/seed_option.cpp
  src/summary.cpp
)
target_include_directories(exoservo_cli PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(exoservo_cli PUBLIC exoservo::sim exoservo::replay exoservo::live exoservo::robotsim exoservo::calibrate exoservo::vision exoservo::datasets exoservo::calibration exoservo::report exoservo::robotlink
                                   PRIVATE CLI11::CLI11 fmt::fmt nlohmann_json::nlohmann_json)
exoservo_warnings(exoservo_cli)
add_executable(exoservo src/main.cpp)
target_link_libraries(exoservo PRIVATE exoservo_cli CLI11::CLI11 fmt::fmt)
exoservo_warnings(exoservo)
install(TARGETS exoservo RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
# CLI11 (2.1, header-only, no compiled mode) costs about 8 s of compilation in every file that
# includes it, and every subcommand does: two unity batches parse it twice instead of eight times
# (this target's build 57 s → 21 s on two cores). The sources stay one file per subcommand.
set_target_properties(exoservo_cli PROPERTIES UNITY_BUILD ${EXOSERVO_UNITY_BUILD} UNITY_BUILD_BATCH_SIZE 6)
