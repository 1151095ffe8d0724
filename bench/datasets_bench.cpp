// Recording (issue 11): does the dataset writer keep up with a live session — 2 kHz joint and
// estimate rows, 30 Hz measurements and 640×480 frames — without dropping anything, when the
// producer never waits (as in a live run)? BM_RecordInRealTime paces one second of session on
// the wall clock and counts what the writer dropped (the figure: frames_dropped and rows_dropped,
// 0 is the goal); BM_WriterThroughput writes as fast as it can and reports rows and frames per
// second against the 2000 and 30 a session needs.
#include <benchmark/benchmark.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <random>
#include <thread>

#include "exoservo/datasets/writer.hpp"

namespace {

using namespace exoservo;
namespace fs = std::filesystem;

// A camera-like frame: a smooth scene with sensor noise (noise is what makes PNG slow).
vision::Image frame_image() {
  vision::Image im;
  im.width = 640;
  im.height = 480;
  im.channels = 1;
  im.data.resize(640 * 480);
  std::mt19937 rng(7);
  std::normal_distribution<double> noise(0.0, 2.0);
  for (int y = 0; y < 480; ++y) {
    for (int x = 0; x < 640; ++x) {
      const double v = 90.0 + 60.0 * std::sin(x * 0.02) * std::cos(y * 0.015) + noise(rng);
      im.data[static_cast<std::size_t>(y * 640 + x)] = static_cast<std::uint8_t>(std::clamp(v, 0.0, 255.0));
    }
  }
  return im;
}

datasets::DatasetMeta bench_meta() {
  datasets::DatasetMeta m;
  m.exoservo_version = "bench";
  m.created_utc = datasets::utc_now();
  m.producer = "run";
  return m;
}

std::string fresh(const char* name, long k) {
  const std::string dir = "/tmp/exoservo_bench_" + std::string(name) + "_" + std::to_string(getpid()) + "_" +
                          std::to_string(k);
  fs::remove_all(dir);
  return dir;
}

datasets::JointRow joint_row(std::int64_t k) {
  datasets::JointRow r;
  r.t_ns = 500000 * k;
  r.q = core::Vector7::Constant(0.3 + 1e-5 * static_cast<double>(k));
  r.dq.setConstant(0.01);
  r.tau_command.setConstant(1.5);
  r.tau_sent.setConstant(1.4);
  return r;
}

void BM_RecordInRealTime(benchmark::State& state) {
  const vision::Image image = frame_image();
  datasets::MeasurementRow m;
  m.measurement.status = core::MeasurementStatus::kValid;
  datasets::EstimateRow e;
  std::uint64_t frames_dropped = 0;
  std::uint64_t rows_dropped = 0;
  double bytes = 0.0;
  long run = 0;
  for (auto _ : state) {
    datasets::WriterConfig config;
    config.images = true;  // wait_when_full stays false: a live producer never waits
    const std::string dir = fresh("realtime", run++);
    {
      datasets::DatasetWriter w(dir, bench_meta(), config);
      const auto start = std::chrono::steady_clock::now();
      for (std::int64_t k = 0; k < 2000; ++k) {  // one second at 2 kHz, on the wall clock
        std::this_thread::sleep_until(start + std::chrono::microseconds(500 * k));
        w.joints(joint_row(k));
        e.t_ns = 500000 * k;
        w.estimate(e);
        if (k % 66 == 0) {  // 30 Hz
          m.t_arrival_ns = e.t_ns;
          w.measurement(m);
          w.frame(e.t_ns, static_cast<std::uint64_t>(k / 66), image);
        }
      }
      w.close();
      const datasets::WriterStats s = w.stats();
      frames_dropped += s.images_dropped;
      rows_dropped += s.joints_dropped + s.estimates_dropped + s.measurements_dropped;
      bytes += static_cast<double>(s.bytes);
    }
    fs::remove_all(dir);
  }
  const auto n = static_cast<double>(state.iterations());
  state.counters["frames_dropped"] = static_cast<double>(frames_dropped);
  state.counters["rows_dropped"] = static_cast<double>(rows_dropped);
  state.counters["MB_per_recorded_minute"] = bytes / n / 1e6 * 60.0;
}
BENCHMARK(BM_RecordInRealTime)->Unit(benchmark::kMillisecond)->Iterations(3);

void BM_WriterThroughput(benchmark::State& state) {
  const vision::Image image = frame_image();
  datasets::EstimateRow e;
  double rows = 0.0;
  double frames = 0.0;
  long run = 0;
  for (auto _ : state) {
    datasets::WriterConfig config;
    config.images = true;
    config.wait_when_full = true;  // as fast as the writer can take them, nothing lost
    const std::string dir = fresh("throughput", run++);
    {
      datasets::DatasetWriter w(dir, bench_meta(), config);
      for (std::int64_t k = 0; k < 20000; ++k) {
        w.joints(joint_row(k));
        e.t_ns = 500000 * k;
        w.estimate(e);
        if (k % 66 == 0) {  // 30 Hz of frames per 2 kHz of rows
          w.frame(e.t_ns, static_cast<std::uint64_t>(k), image);
        }
      }
      w.close();
      rows += 20000.0;
      frames += static_cast<double>(w.stats().images);
    }
    fs::remove_all(dir);
  }
  state.counters["rows_per_s"] = benchmark::Counter(rows, benchmark::Counter::kIsRate);
  state.counters["frames_per_s"] = benchmark::Counter(frames, benchmark::Counter::kIsRate);
}
BENCHMARK(BM_WriterThroughput)->Unit(benchmark::kMillisecond)->UseRealTime();  // the writer works on its own threads

}  // namespace

BENCHMARK_MAIN();
