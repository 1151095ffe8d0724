// Seed 000's joint-space figures, as `exoservo compare` gives them, held to their spread over
// seeds, and the orders the paper reports (docs/results.md, Seed 000) held on every draw.
//
// The bounds are mean ± 4 standard deviations over seeds 1–8, subject s1, measured on 2026-12-24
// on the less friendly plant (compliant drives included) with the joint observer (the shipped
// session) by
// `bash docs/experiments/spreads.sh DIR`, which runs for each seed N
//   exoservo compare --exercises elbow-flexion-slow,elbow-forearm --controllers smc,ctc,pid
//       --subjects s1 --seed N --out DIR
// The worst moving joint's largest error, deg, measured (reference − encoders: what the paper's
// figures are) and true (reference − the true joint: it also holds the encoder's zero offset, up to
// 0.3°, drawn per seed):
//   elbow-flexion-slow, the elbow: SMC 0.448 ± 0.038 measured, 0.495 ± 0.061 true; CTC 0.240 ±
//   0.046, 0.361 ± 0.121; PID 1.185 ± 0.033, 1.327 ± 0.180;
//   elbow-forearm: SMC 3.982 ± 0.290, 3.934 ± 0.338 and CTC 1.703 ± 0.181, 1.605 ± 0.298 at the
//   forearm; PID 0.870 ± 0.030, 1.006 ± 0.179 at the elbow.
// The orders below held on all eight draws in the measured error; in the true one the offsets
// reorder the slow elbow's CTC and SMC on one of eight. Re-measure them when the loop or the
// plant changes on purpose.
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <nlohmann/json.hpp>

#include "cli_run.hpp"
#include "spread.hpp"

namespace exoservo::testing {
namespace {

struct Expected {
  Spread measured_max_error_deg;
  Spread true_max_error_deg;
  int worst_joint;  // 1-based: 4 elbow, 5 forearm (the same for both figures on every draw)
};

TEST(Seed000Regression, TheElbowFiguresStayWithinTheirSpreadAndThePapersOrdersHold) {
  const std::map<std::string, Expected> expected = {
      {"elbow-flexion-slow/smc", {{0.448, 0.038}, {0.495, 0.061}, 4}},
      {"elbow-flexion-slow/ctc", {{0.240, 0.046}, {0.361, 0.121}, 4}},
      {"elbow-flexion-slow/pid", {{1.185, 0.033}, {1.327, 0.180}, 4}},
      {"elbow-forearm/smc", {{3.982, 0.290}, {3.934, 0.338}, 5}},
      {"elbow-forearm/ctc", {{1.703, 0.181}, {1.605, 0.298}, 5}},
      {"elbow-forearm/pid", {{0.870, 0.030}, {1.006, 0.179}, 4}}};
  std::map<std::string, double> sum, true_sum;
  for (int seed : {1, 2}) {
    const std::string dir = fresh_dir("seed000_s" + std::to_string(seed));
    const CliRun r = run("compare --exercises elbow-flexion-slow,elbow-forearm --controllers smc,ctc,pid --subjects s1 "
                         "--seed " + std::to_string(seed) + " --quiet --out " + dir);
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const nlohmann::json j = nlohmann::json::parse(slurp(dir + "/comparison.json"));
    ASSERT_EQ(j["runs"].size(), 6u);
    std::map<std::string, double> error;
    for (const auto& run_figures : j["runs"]) {
      const std::string key =
          run_figures["exercise"].get<std::string>() + "/" + run_figures["controller"].get<std::string>();
      ASSERT_EQ(expected.count(key), 1u) << key;
      const Expected& e = expected.at(key);
      EXPECT_FALSE(run_figures["stopped"].get<bool>()) << key;
      EXPECT_EQ(run_figures["worst_moving_joint"].get<int>(), e.worst_joint) << key;
      EXPECT_EQ(run_figures["worst_moving_measured_joint"].get<int>(), e.worst_joint) << key;
      error[key] = run_figures["worst_moving_measured_max_abs_error_deg"].get<double>();
      const double true_error = run_figures["worst_moving_max_abs_error_deg"].get<double>();
      sum[key] += error[key];
      true_sum[key] += true_error;
      e.measured_max_error_deg.expect_within(error[key], key + ", measured", seed);
      e.true_max_error_deg.expect_within(true_error, key + ", true", seed);
    }
    // In the measured error, as the paper's. The slow elbow: the model-based laws below PID, CTC
    // below SMC (here; the paper has SMC lowest). The multi-joint exercise: PID better than CTC,
    // as the paper singles out, SMC worst.
    EXPECT_LT(error["elbow-flexion-slow/ctc"], error["elbow-flexion-slow/smc"]) << seed;
    EXPECT_LT(error["elbow-flexion-slow/smc"], error["elbow-flexion-slow/pid"]) << seed;
    EXPECT_LT(error["elbow-forearm/pid"], error["elbow-forearm/ctc"]) << seed;
    EXPECT_LT(error["elbow-forearm/ctc"], error["elbow-forearm/smc"]) << seed;
  }
  // The two draws' mean, held to the eight's mean within four standard errors (SD/√2).
  for (const auto& [key, e] : expected) {
    const auto standard_error = [](const Spread& s) { return Spread{s.mean, s.sd / std::sqrt(2.0)}; };
    standard_error(e.measured_max_error_deg).expect_within(sum[key] / 2.0, key + ", measured, mean of seeds 1–2", 0);
    standard_error(e.true_max_error_deg).expect_within(true_sum[key] / 2.0, key + ", true, mean of seeds 1–2", 0);
  }
}

}  // namespace
}  // namespace exoservo::testing
