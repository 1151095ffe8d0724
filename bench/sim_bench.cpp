// Simulated seconds per wall second of the plant plus a controller at 2 kHz, on one core.
// Goal (issue 3): at least 50× real time. The counter sim_s_per_wall_s is the figure; compare
// medians of --benchmark_repetitions.
#include <benchmark/benchmark.h>

#include "exoservo/control/controller_file.hpp"
#include "exoservo/control/exercise.hpp"
#include "exoservo/control/therapy_tick.hpp"
#include "exoservo/kinematics/anthropometrics.hpp"
#include "exoservo/sim/plant.hpp"
#include "models.hpp"

namespace {

using namespace exoservo;
constexpr double kDt = 0.0005;

// The default session of config/sim/default.yaml, built in code.
void BM_PlantAndController(benchmark::State& state, const char* controller_name) {
  const kinematics::RobotModel robot = testing::shipped_robot();
  const sim::Subject subject = sim::load_subject(testing::shipped_file("subjects", "s1"));
  sim::PlantConfig plant_config;
  plant_config.coulomb << 1.5, 1.5, 0.8, 0.8, 0.4, 0.2, 0.2;
  plant_config.viscous << 0.4, 0.4, 0.2, 0.2, 0.1, 0.05, 0.05;
  plant_config.encoder_counts_per_rev << 8640, 8640, 7680, 7680, 4800, 3072, 3072;
  plant_config.velocity_filter_hz = 20;
  control::NominalModel nominal;
  nominal.model =
      kinematics::with_subject_arm(kinematics::with_diagonal_inertias(robot), kinematics::arm_segments(1.77, 81));
  for (auto& j : nominal.model.joints) {
    j.armature = 0.0;
  }
  nominal.coulomb << 1.0, 1.0, 0.5, 0.5, 0.3, 0.15, 0.15;
  const control::Exercise exercise =
      control::load_exercise(testing::shipped_file("exercises", "elbow-flexion-slow"), robot);
  control::JointTherapyTick tick(
      control::exercise_trajectory(exercise),
      control::load_controller(testing::shipped_file("controllers", controller_name), nominal),
      control::SafetySupervisor(nominal.model, control::SupervisorLimits{}), kDt);
  sim::SimulatedExoskeleton plant(sim::make_true_model(robot, subject, plant_config, 1), plant_config, subject, kDt,
                                  exercise.rest, 1);
  core::TickSample sample;
  long k = 0;
  for (auto _ : state) {
    tick(static_cast<double>(k++) * kDt, plant, sample);
    plant.advance();
    benchmark::DoNotOptimize(sample);
  }
  state.counters["sim_s_per_wall_s"] =
      benchmark::Counter(static_cast<double>(state.iterations()) * kDt, benchmark::Counter::kIsRate);
}

BENCHMARK_CAPTURE(BM_PlantAndController, pid, "pid");
BENCHMARK_CAPTURE(BM_PlantAndController, ctc, "ctc");
BENCHMARK_CAPTURE(BM_PlantAndController, smc, "smc");

}  // namespace

BENCHMARK_MAIN();
