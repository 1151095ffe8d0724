find_package(GTest REQUIRED)
include(GoogleTest)

# The sanitizer stage (CMakePresets.json, the asan test preset) leaves out the binaries labelled
# `heavy` below and five long cases whose code lighter cases cover under the sanitizers:
#   Cli.ReplayReproducesARecordingExactly...  (a 20 s rendered session tracked twice): the
#     shipped sample's exact replay and the paused recording's replay (cli_dataset_test.cpp);
#   Faults.TheProtocolIsTransparentAndItsWatchdogsAct (five sessions through the protocol):
#     robotlink_test, Faults.AStuckEncoderAndAWeakDriveBrakeInsteadOfHolding, the live tests;
#   CartesianSession.TheNullSpacePull... (six repetitions of reaching): the other Cartesian sessions;
#   CartesianSession.AdaptingTheKinematicsLowersTheError... (six sessions, 38 s under the sanitizers):
#     the other Cartesian sessions run the same adaptation;
#   Tracker.AThousandFrameTrackedSequence...: the tracker's other cases on rendered frames.
# exoservo_add_test(<name> [SERIAL] SOURCES ... LIBS ... [LABELS ...]): one GoogleTest binary, its cases registered with
# CTest one by one (gtest_discover_tests). Built in unity batches of three files: GoogleTest, Eigen
# and the module headers are parsed once per batch (the tests' build 116 s → 80 s on two cores),
# so helpers shared by test files belong in tests/support, not copied into anonymous namespaces.
function(exoservo_add_test name)
  cmake_parse_arguments(ARG "SERIAL" "" "SOURCES;LIBS;LABELS" ${ARGN})
  set(properties TIMEOUT 300)
  if(ARG_LABELS)
    list(APPEND properties LABELS "${ARG_LABELS}")
  endif()
  if(ARG_SERIAL)
    list(APPEND properties RUN_SERIAL TRUE)
  endif()
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} GTest::gtest GTest::gtest_main)
  exoservo_warnings(${name})
  set_target_properties(${name} PROPERTIES UNITY_BUILD ${EXOSERVO_UNITY_BUILD} UNITY_BUILD_BATCH_SIZE 3)
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES ${properties})
endfunction()

exoservo_add_test(core_test
  SOURCES core/clock_test.cpp core/config_node_test.cpp core/error_test.cpp core/mailbox_test.cpp core/number_text_test.cpp core/statistics_test.cpp
  LIBS exoservo::core)

exoservo_add_test(kinematics_test
  SOURCES
    kinematics/anthropometrics_test.cpp
    kinematics/dynamic_regressor_test.cpp
    kinematics/dynamics_test.cpp
    kinematics/jacobian_test.cpp
    kinematics/kdl_crosscheck_test.cpp
    kinematics/pseudo_inverse_test.cpp
    kinematics/regressor_test.cpp
    kinematics/robot_file_test.cpp
    kinematics/robot_model_test.cpp
    kinematics/swivel_angle_test.cpp
  LIBS exoservo::kinematics exoservo_test_support)

exoservo_add_test(adaptive_test
  SOURCES adaptive/estimated_dynamics_test.cpp adaptive/estimators_test.cpp adaptive/joint_observer_gain_test.cpp
    adaptive/kinematic_adaptation_test.cpp
  LIBS exoservo::adaptive exoservo_test_support)

exoservo_add_test(control_test
  SOURCES control/adaptive_jacobian_test.cpp control/base_frame_reference_test.cpp control/cartesian_exercise_test.cpp control/controllers_test.cpp control/exercise_test.cpp
          control/session_tick_test.cpp control/supervisor_test.cpp control/task_clock_test.cpp control/task_space_reference_test.cpp
          control/trajectory_test.cpp
  LIBS exoservo::control exoservo_test_support)
target_include_directories(control_test PRIVATE ${PROJECT_SOURCE_DIR}/control/src)  # task_space_reference.hpp

exoservo_add_test(sim_test
  SOURCES sim/camera_rig_test.cpp sim/cuff_test.cpp sim/transmission_test.cpp sim/cartesian_session_test.cpp sim/plant_test.cpp sim/resistance_test.cpp sim/session_test.cpp sim/joint_observer_test.cpp sim/adaptive_tde_options_test.cpp
  LIBS exoservo::sim exoservo::report exoservo_test_support)

exoservo_add_test(session_test
  SOURCES session/session_test.cpp
  LIBS exoservo::session exoservo_test_support)

exoservo_add_test(replay_test
  SOURCES replay/read_ahead_test.cpp replay/write_behind_test.cpp
  LIBS exoservo::replay)

exoservo_add_test(robotlink_test
  SOURCES robotlink/link_test.cpp robotlink/protocol_test.cpp
  LIBS exoservo::robotlink)

find_package(nlohmann_json 3 REQUIRED)
exoservo_add_test(report_test
  SOURCES report/report_test.cpp
  LIBS exoservo::report nlohmann_json::nlohmann_json)

# The real-time test owns the process's malloc (support/alloc_counter.cpp), so it is its own binary.
if(EXOSERVO_SANITIZERS)
  set(alloc_counter support/alloc_counter_unavailable.cpp)
else()
  set(alloc_counter support/alloc_counter.cpp)
endif()
exoservo_add_test(realtime_test
  SOURCES kinematics/realtime_test.cpp control/realtime_test.cpp datasets/realtime_test.cpp ${alloc_counter}
  LIBS exoservo::sim exoservo::datasets exoservo_test_support)

find_package(Ceres 2 REQUIRED)
find_package(OpenCV REQUIRED COMPONENTS core calib3d imgcodecs videoio)
exoservo_add_test(calibration_test
  SOURCES calibration/calibration_file_test.cpp calibration/extrinsics_test.cpp calibration/intrinsics_test.cpp
          calibration/plan_test.cpp
  LIBS exoservo::calibration exoservo::sim exoservo::control exoservo_test_support Ceres::ceres ${OpenCV_LIBS})
target_include_directories(calibration_test PRIVATE ${PROJECT_SOURCE_DIR}/calibration/src)
target_include_directories(calibration_test SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})

exoservo_add_test(datasets_test
  SOURCES datasets/dataset_test.cpp datasets/add_truth_test.cpp
  LIBS exoservo::datasets)

find_package(OpenCV REQUIRED COMPONENTS core calib3d imgcodecs videoio)
exoservo_add_test(cli_test
  SOURCES apps/cli_test.cpp apps/cli_dataset_test.cpp apps/cli_calibrate_test.cpp apps/cli_faults_test.cpp
  LIBS exoservo::kinematics exoservo::vision exoservo_test_support nlohmann_json::nlohmann_json ${OpenCV_LIBS})
target_include_directories(cli_test SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})
target_compile_definitions(cli_test PRIVATE EXOSERVO_BINARY="$<TARGET_FILE:exoservo>"
                                           EXOSERVO_SOURCE_CONFIG_DIR="${PROJECT_SOURCE_DIR}/config")
add_dependencies(cli_test exoservo)

# Issue 12's calibration end to end through the binary: about 100 s of simulation, so labelled
# The live session on the wall clock, two processes on loopback: serial, so that no other test
# competes for the two cores while a 10 ms watchdog runs.
exoservo_add_test(cli_live_test SERIAL
  SOURCES apps/cli_live_test.cpp
  LIBS exoservo::robotlink exoservo::datasets nlohmann_json::nlohmann_json yaml-cpp)
target_compile_definitions(cli_live_test PRIVATE EXOSERVO_BINARY="$<TARGET_FILE:exoservo>"
                                            EXOSERVO_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
if(EXOSERVO_SANITIZERS)
  # mlockall over AddressSanitizer's shadow memory is not something to ask for in a test.
  target_compile_definitions(cli_live_test PRIVATE EXOSERVO_SANITIZED=1)
endif()
add_dependencies(cli_live_test exoservo)
exoservo_add_test(cli_live_camera_test SERIAL
  SOURCES apps/cli_live_camera_test.cpp
  LIBS exoservo::robotlink nlohmann_json::nlohmann_json
  LABELS heavy)
target_compile_definitions(cli_live_camera_test PRIVATE EXOSERVO_BINARY="$<TARGET_FILE:exoservo>")
add_dependencies(cli_live_camera_test exoservo)

# The live runtime's pieces (its stop cause; the camera path of `robot-server` and `run`, on
# loopback) and the simulated robot's firmware.
exoservo_add_test(live_test
  SOURCES live/live_camera_test.cpp live/stop_cause_test.cpp
  LIBS exoservo::live exoservo::robotsim exoservo_test_support ${OpenCV_LIBS})
target_include_directories(live_test SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})
exoservo_add_test(robotsim_test
  SOURCES robotsim/robot_firmware_test.cpp
  LIBS exoservo::robotsim exoservo_test_support)

# Seed 000's and seed 001's figures against their spread over seeds (twelve joint sessions, six
# rendered Cartesian ones): `heavy`, the sanitizer stage runs the same sessions' code in cli_test
# and sim_test.
exoservo_add_test(seed_regression_test
  SOURCES apps/seed000_regression_test.cpp apps/seed001_regression_test.cpp
  LIBS nlohmann_json::nlohmann_json
  LABELS heavy)
target_compile_definitions(seed_regression_test PRIVATE EXOSERVO_BINARY="$<TARGET_FILE:exoservo>")
add_dependencies(seed_regression_test exoservo)

# `heavy` and left out of the sanitizer stage (CMakePresets.json), where calibration_test and
# cli_test cover the same code.
exoservo_add_test(calibration_end_to_end_test
  SOURCES apps/calibration_end_to_end_test.cpp
  LIBS exoservo::calibration exoservo::sim exoservo_test_support nlohmann_json::nlohmann_json
  LABELS heavy)
target_compile_definitions(calibration_end_to_end_test PRIVATE EXOSERVO_BINARY="$<TARGET_FILE:exoservo>")
add_dependencies(calibration_end_to_end_test exoservo)

# find_package(exoservo) from an installed tree, by a project that is not this one.
add_test(NAME install.consumer_project_links_kinematics
  COMMAND ${CMAKE_COMMAND}
    -DBUILD_DIR=${PROJECT_BINARY_DIR}
    -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/install-test
    -DCONSUMER_DIR=${CMAKE_CURRENT_SOURCE_DIR}/install/consumer
    -DGENERATOR=${CMAKE_GENERATOR}
    -P ${CMAKE_CURRENT_SOURCE_DIR}/install/run_consumer.cmake)
set_tests_properties(install.consumer_project_links_kinematics PROPERTIES TIMEOUT 600)

exoservo_add_test(vision_test
  SOURCES vision/camera_file_test.cpp vision/camera_model_test.cpp vision/frame_source_test.cpp
          vision/simulated_camera_test.cpp vision/tag_grid_test.cpp vision/tracker_accuracy_test.cpp
          vision/tracker_test.cpp
  LIBS exoservo::vision exoservo::report exoservo_test_support apriltag::apriltag ${OpenCV_LIBS})
target_include_directories(vision_test SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})
