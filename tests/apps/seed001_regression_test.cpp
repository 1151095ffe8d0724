// Seed 001's reaching figures on the rendered camera, as `exoservo compare` gives them, held to the
// spread they show over seeds: a regression moves a figure out of what the plant's draws explain.
//
// The bounds are mean ± 4 standard deviations over seeds 1–8, subject s1, measured on 2026-12-24
// on the less friendly plant (compliant drives included) with the joint observer, TDE on the sent
// torque and k_f = 30 (the
// shipped session and controller files) by
// `bash docs/experiments/spreads.sh DIR`, which runs for each seed N
//   exoservo compare --exercises reaching --controllers adaptive-tde,adaptive-tde-norec
//       --subjects s1 --seed N --out DIR
// (tracking-phase true RMS error, mm: adaptive-tde 2.06 ± 0.15, adaptive-tde-norec 2.40 ± 0.36;
// adaptive-tde's base-frame error 3.26 ± 0.53 mm, its sent torque above 10 Hz 0.619 ± 0.019 N·m
// and chattering 0.1322 ± 0.0034 N·m/tick; norec over adaptive-tde 1.17 on average, 0.96 to 1.38).
// Re-measure them when the loop or the plant changes on purpose (docs/results.md, Seed 001).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include <nlohmann/json.hpp>

#include "cli_run.hpp"
#include "spread.hpp"

namespace exoservo::testing {
namespace {

TEST(Seed001Regression, TheReachingFiguresStayWithinTheirSpreadOverSeeds) {
  const Spread tde_error_mm{2.059, 0.149};
  const Spread norec_error_mm{2.402, 0.359};
  const Spread tde_base_error_mm{3.265, 0.534};
  const Spread tde_fast_torque_nm{0.619, 0.019};
  const Spread tde_chattering_nm{0.1322, 0.0034};
  double ratio_sum = 0.0;
  double tde_sum = 0.0;
  const int seeds[] = {1, 2, 3};
  for (int seed : seeds) {
    const std::string dir = fresh_dir("seed001_s" + std::to_string(seed));
    const CliRun r = run("compare --exercises reaching --controllers adaptive-tde,adaptive-tde-norec --subjects s1 "
                         "--seed " + std::to_string(seed) + " --quiet --out " + dir);
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const nlohmann::json j = nlohmann::json::parse(slurp(dir + "/comparison.json"));
    ASSERT_EQ(j["runs"].size(), 2u);
    const nlohmann::json& tde = j["runs"][0];
    const nlohmann::json& norec = j["runs"][1];
    ASSERT_EQ(tde["controller"], "adaptive-tde");
    ASSERT_EQ(norec["controller"], "adaptive-tde-norec");
    EXPECT_FALSE(tde["stopped"].get<bool>());
    EXPECT_FALSE(norec["stopped"].get<bool>());
    const double tde_mm = 1e3 * tde["cartesian_tracking_rms_error_m"].get<double>();
    const double norec_mm = 1e3 * norec["cartesian_tracking_rms_error_m"].get<double>();
    tde_error_mm.expect_within(tde_mm, "adaptive-tde's error", seed);
    norec_error_mm.expect_within(norec_mm, "adaptive-tde-norec's error", seed);
    tde_base_error_mm.expect_within(1e3 * tde["base_frame_tracking_rms_error_m"].get<double>(),
                                    "adaptive-tde's base-frame error", seed);
    tde_fast_torque_nm.expect_within(tde["torque_high_frequency_rms_nm"].get<double>(), "τ above 10 Hz", seed);
    tde_chattering_nm.expect_within(tde["chattering"].get<double>(), "chattering", seed);
    ratio_sum += norec_mm / tde_mm;
    tde_sum += tde_mm;
    std::printf("seed %d: adaptive-tde %.2f mm, norec %.2f mm\n", seed, tde_mm, norec_mm);
  }
  // The recursive estimator lowers the error on average over draws (on this plant on five of eight,
  // by 1.21–1.38 times, and on three it costs 1–4 %: 1.17 ± 0.18 over the eight); without it the
  // two laws are the same and the ratio is exactly 1.
  EXPECT_GT(ratio_sum / 3.0, 1.0);
  // The three draws' mean, held to the eight's mean within four standard errors (SD/√3): a
  // tighter check than each draw's band, against a regression that moves every draw a little.
  const Spread tde_mean_mm{tde_error_mm.mean, tde_error_mm.sd / std::sqrt(3.0)};
  tde_mean_mm.expect_within(tde_sum / 3.0, "adaptive-tde's error, mean of seeds 1–3", 0);
}

}  // namespace
}  // namespace exoservo::testing
