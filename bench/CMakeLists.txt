find_package(benchmark REQUIRED)

add_executable(bench_kinematics kinematics_bench.cpp)
target_link_libraries(bench_kinematics PRIVATE exoservo::kinematics exoservo_test_support benchmark::benchmark)
target_include_directories(bench_kinematics PRIVATE ${PROJECT_SOURCE_DIR}/tests/support)
exoservo_warnings(bench_kinematics)

# Smoke run in the test suite: the benchmark must build and run. Timing goals are read from a full
# run (see README), never asserted in a test: these machines are shared and noisy.
if(EXOSERVO_BUILD_TESTS)
  add_test(NAME bench.kinematics_runs
           COMMAND bench_kinematics --benchmark_min_time=0.01 --benchmark_filter=Tick)
endif()

add_executable(bench_sim sim_bench.cpp)
target_link_libraries(bench_sim PRIVATE exoservo::sim exoservo_test_support benchmark::benchmark)
exoservo_warnings(bench_sim)
if(EXOSERVO_BUILD_TESTS)
  add_test(NAME bench.sim_runs COMMAND bench_sim --benchmark_min_time=0.01 --benchmark_filter=PlantAndController)
endif()

add_executable(bench_control control_bench.cpp)
target_link_libraries(bench_control PRIVATE exoservo::sim exoservo_test_support benchmark::benchmark)
exoservo_warnings(bench_control)
if(EXOSERVO_BUILD_TESTS)
  add_test(NAME bench.control_runs COMMAND bench_control --benchmark_min_time=0.01)
endif()

add_executable(bench_vision vision_bench.cpp)
target_link_libraries(bench_vision PRIVATE exoservo::vision exoservo_test_support apriltag::apriltag benchmark::benchmark)
exoservo_warnings(bench_vision)
if(EXOSERVO_BUILD_TESTS)
  add_test(NAME bench.vision_runs COMMAND bench_vision --benchmark_min_time=0.01)
endif()

add_executable(bench_datasets datasets_bench.cpp)
target_link_libraries(bench_datasets PRIVATE exoservo::datasets benchmark::benchmark)
exoservo_warnings(bench_datasets)
if(EXOSERVO_BUILD_TESTS)
  add_test(NAME bench.datasets_runs COMMAND bench_datasets --benchmark_filter=Throughput --benchmark_min_time=0.01)
endif()

add_executable(bench_replay replay_bench.cpp)
target_link_libraries(bench_replay PRIVATE exoservo::replay exoservo::sim benchmark::benchmark)
target_compile_definitions(bench_replay PRIVATE EXOSERVO_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
exoservo_warnings(bench_replay)
if(EXOSERVO_BUILD_TESTS)
  add_test(NAME bench.replay_runs COMMAND bench_replay --sample --benchmark_min_time=0.01)
endif()

find_package(OpenCV REQUIRED COMPONENTS core calib3d)
add_executable(bench_calibration calibration_bench.cpp)
target_link_libraries(bench_calibration PRIVATE exoservo::calibration exoservo::sim exoservo_test_support
                                                ${OpenCV_LIBS} benchmark::benchmark)
target_include_directories(bench_calibration SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})
exoservo_warnings(bench_calibration)
if(EXOSERVO_BUILD_TESTS)
  add_test(NAME bench.calibration_runs COMMAND bench_calibration --benchmark_min_time=0.01)
endif()
