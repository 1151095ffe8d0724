// Simulated seconds per wall second of the plant plus a controller at 2 kHz, on one core.
// Goals: joint sessions at least 50× real time (issue 3); Cartesian sessions with the camera in
// the loop at least 30× with the ideal camera and 3× with the rendered one (issue 5). The counter
// sim_s_per_wall_s is the figure; compare medians of --benchmark_repetitions.
#include <benchmark/benchmark.h>

#include "exoservo/control/controller_file.hpp"
#include "exoservo/control/exercise.hpp"
#include "exoservo/control/session_tick.hpp"
#include "exoservo/kinematics/anthropometrics.hpp"
#include "exoservo/sim/plant.hpp"
#include "models.hpp"
#include "sim_defaults.hpp"

namespace {

using namespace exoservo;
constexpr double kDt = 0.0005;

// The default session of config/sim/default.yaml, built in code.
void BM_PlantAndController(benchmark::State& state, const char* controller_name) {
  const kinematics::RobotModel robot = testing::shipped_robot();
  const sim::Subject subject = sim::load_subject(testing::shipped_file("subjects", "s1"));
  const sim::PlantConfig plant_config = testing::default_plant();
  const control::Exercise exercise =
      control::load_exercise(testing::shipped_file("exercises", "elbow-flexion-slow"), robot);
  session::LoopSetup loop;
  loop.robot = robot;
  loop.nominal = testing::default_nominal(robot);
  loop.task = control::TherapyTask::joint(exercise);
  loop.tick.dt = kDt;
  control::SessionTick tick = session::make_session_tick(
      loop,
      control::load_controller(testing::shipped_file("controllers", controller_name), loop.nominal, loop.task, robot,
                               kDt),
      core::Isometry3::Identity());
  sim::SimulatedExoskeleton plant(sim::make_true_model(robot, subject, plant_config, 1), plant_config, subject, kDt,
                                  exercise.rest, 1);
  core::MeasurementMailbox mailbox;
  control::SessionLog log;
  control::TickRecord record;
  long k = 0;
  for (auto _ : state) {
    tick(static_cast<double>(k++) * kDt, plant, mailbox, log, record);
    plant.advance();
    benchmark::DoNotOptimize(record);
  }
  state.counters["sim_s_per_wall_s"] =
      benchmark::Counter(static_cast<double>(state.iterations()) * kDt, benchmark::Counter::kIsRate);
}

BENCHMARK_CAPTURE(BM_PlantAndController, pid, "pid");
BENCHMARK_CAPTURE(BM_PlantAndController, ctc, "ctc");
BENCHMARK_CAPTURE(BM_PlantAndController, smc, "smc");

// The reaching session of `exoservo sim`: plant, camera (rendered and tracked, or ideal), fusion,
// adaptive-tde and supervisor, 3 s of it per iteration (the camera's work comes at 30 Hz, so a
// single tick would not be representative). The figure is the loop's own rate (the session's
// wall clock around the loop, as `exoservo sim` reports it), without building the plant.
void BM_CartesianSession(benchmark::State& state, sim::CameraMode mode) {
  sim::SessionSetup setup = testing::session_setup("reaching", "s1", mode);
  control::CartesianExercise exercise =
      control::load_cartesian_exercise(testing::shipped_file("exercises", "reaching"), setup.loop.robot);
  exercise.targets.resize(1);
  setup.loop.task = control::TherapyTask::cartesian(exercise);
  double simulated = 0.0;
  double loop_wall = 0.0;
  for (auto _ : state) {
    const sim::SessionResult r = sim::run_session(setup, testing::controller_for(setup, "adaptive-tde"));
    simulated += static_cast<double>(r.log.size()) * setup.loop.tick.dt;
    loop_wall += r.loop.wall_seconds;
    benchmark::DoNotOptimize(r.log.records().back());
  }
  state.counters["sim_s_per_wall_s"] = simulated / loop_wall;
}
BENCHMARK_CAPTURE(BM_CartesianSession, ideal_camera, sim::CameraMode::kIdeal)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_CartesianSession, rendered_camera, sim::CameraMode::kRendered)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
