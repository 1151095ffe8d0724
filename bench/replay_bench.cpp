// Replay speed (issue 11: with the tracker ≥ 10× the recording's real time, estimators only ≥ 200×),
// timed as `exoservo replay` runs: reading and checking the dataset, the loop, writing the files.
// The dataset is the default `reaching` session (17.6 s, adaptive-tde, s1, rendered camera),
// recorded once by `exoservo sim --record` at start-up; with `--sample` the shipped 1.9 s sample
// instead (the smoke test in the suite: no recording, a few ms).
// Counter `x_real_time`: seconds of recording replayed per second of wall time, the whole command;
// `loop_x_real_time`: the same of the loop alone, the figure the replay's metrics.json reports.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cstring>
#include <fstream>
#include <nlohmann/json.hpp>
#include <vector>
#include <filesystem>
#include <string>

#include "exoservo/datasets/reader.hpp"
#include "exoservo/replay/replay_pacer.hpp"
#include "exoservo/replay/replay_session.hpp"
#include "exoservo/sim/simulated_run.hpp"

namespace {

namespace fs = std::filesystem;

std::string g_dataset;
double g_duration_s = 0.0;

void record_reaching(const std::string& dir) {
  exoservo::sim::SimulationRequest r;
  r.exercise = "reaching";
  r.controller = "adaptive-tde";
  r.subject = "s1";
  r.out_dir = dir + "/run";
  r.record_dir = dir + "/data";
  r.show_progress = false;
  exoservo::sim::run_simulation(r);
  g_dataset = r.record_dir;
}

void BM_Replay(benchmark::State& state, bool tracker) {
  const std::string out = (fs::temp_directory_path() / "exoservo-bench-replay-out").string();
  std::vector<double> loop_factors;
  for (auto _ : state) {
    state.PauseTiming();
    fs::remove_all(out);
    state.ResumeTiming();
    exoservo::replay::ReplayRequest request;
    request.dataset = g_dataset;
    request.out_dir = out;
    request.recorded_measurements = !tracker;
    request.show_progress = false;
    benchmark::DoNotOptimize(exoservo::replay::run_replay(request));
    state.PauseTiming();
    std::ifstream metrics(out + "/metrics.json");
    loop_factors.push_back(nlohmann::json::parse(metrics)["replay"]["real_time_factor"].get<double>());
    state.ResumeTiming();
  }
  fs::remove_all(out);
  state.counters["x_real_time"] = benchmark::Counter(g_duration_s, benchmark::Counter::kIsIterationInvariantRate);
  // The loop's own figure, as the replay's metrics.json gives it (replay.real_time_factor): the
  // median over this run's iterations.
  std::nth_element(loop_factors.begin(), loop_factors.begin() + static_cast<std::ptrdiff_t>(loop_factors.size() / 2),
                   loop_factors.end());
  state.counters["loop_x_real_time"] = loop_factors[loop_factors.size() / 2];
}

// The recorded ticks alone, parsed on the reader's thread as a replay reads them (TickPrefetcher):
// the replay without images runs no faster than this, whatever its tick costs.
void BM_ReadRecordedTicks(benchmark::State& state) {
  for (auto _ : state) {
    exoservo::replay::TickPrefetcher ticks(g_dataset);
    std::int64_t n = 0;
    while (ticks.next() != nullptr) {
      ++n;
    }
    benchmark::DoNotOptimize(n);
  }
  state.counters["x_real_time"] = benchmark::Counter(g_duration_s, benchmark::Counter::kIsIterationInvariantRate);
}

BENCHMARK(BM_ReadRecordedTicks)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK_CAPTURE(BM_Replay, tracker, true)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK_CAPTURE(BM_Replay, estimators_only, false)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace

int main(int argc, char** argv) {
  bool sample = false;
  int kept = 1;
  for (int i = 1; i < argc; ++i) {
    if (std::strcmp(argv[i], "--sample") == 0) {
      sample = true;
    } else {
      argv[kept++] = argv[i];
    }
  }
  argc = kept;
  benchmark::Initialize(&argc, argv);
  const std::string work = (fs::temp_directory_path() / "exoservo-bench-replay").string();
  if (sample) {
    g_dataset = std::string(EXOSERVO_SOURCE_DIR) + "/datasets/samples/reach-short";
  } else {
    fs::remove_all(work);
    record_reaching(work);
  }
  g_duration_s = exoservo::datasets::summarise(g_dataset).duration_s;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  fs::remove_all(work);
  return 0;
}
