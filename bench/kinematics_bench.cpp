// exoservo's model evaluation beside Orocos KDL's, same chain, same configurations, same run.
// Goal (issue 2): the whole tick evaluation (M, C q̇, G, J, J̇, J⁺) at most half of KDL's time for
// the same quantities, and under 3 µs median. Run with --benchmark_repetitions=10
// --benchmark_report_aggregates_only=true and compare medians.
#include <benchmark/benchmark.h>

#include <vector>

#include "exoservo/kinematics/dynamic_regressor.hpp"
#include "tick_evaluation.hpp"
#include "kdl_reference.hpp"
#include "models.hpp"
#include "random_state.hpp"

namespace {

using namespace exoservo;
using kinematics::Vector7;

struct Fixture {
  kinematics::RobotModel model = testing::robot_with_subject();
  std::vector<Vector7> q;
  std::vector<Vector7> dq;
  Fixture() {
    testing::RandomState rnd(51);
    for (int i = 0; i < 256; ++i) {
      q.push_back(rnd.configuration(model));
      dq.push_back(rnd.vector(1.5));
    }
  }
};

Fixture& fixture() {
  static Fixture f;
  return f;
}

// Cycles through the configurations so nothing is constant-folded or perfectly cached.
template <typename F>
void cycle(benchmark::State& state, F&& f) {
  const Fixture& fx = fixture();
  std::size_t i = 0;
  for (auto _ : state) {
    f(fx.q[i], fx.dq[i]);
    i = (i + 1) % fx.q.size();
  }
}

void BM_ForwardKinematics_exoservo(benchmark::State& state) {
  kinematics::Frames frames;
  cycle(state, [&](const Vector7& q, const Vector7&) {
    kinematics::forward_kinematics(fixture().model, q, frames);
    benchmark::DoNotOptimize(frames.T_base_tool);
  });
}
void BM_ForwardKinematics_KDL(benchmark::State& state) {
  testing::KdlReference kdl(fixture().model);
  cycle(state, [&](const Vector7& q, const Vector7&) { benchmark::DoNotOptimize(kdl.tool_pose(q)); });
}

void BM_Jacobian_exoservo(benchmark::State& state) {
  kinematics::Frames frames;
  cycle(state, [&](const Vector7& q, const Vector7&) {
    kinematics::forward_kinematics(fixture().model, q, frames);
    benchmark::DoNotOptimize(kinematics::tool_jacobian(frames));
  });
}
void BM_Jacobian_KDL(benchmark::State& state) {
  testing::KdlReference kdl(fixture().model);
  cycle(state, [&](const Vector7& q, const Vector7&) { benchmark::DoNotOptimize(kdl.jacobian(q)); });
}

void BM_MassMatrix_exoservo(benchmark::State& state) {
  kinematics::Frames frames;
  cycle(state, [&](const Vector7& q, const Vector7&) {
    kinematics::forward_kinematics(fixture().model, q, frames);
    benchmark::DoNotOptimize(kinematics::mass_matrix(fixture().model, frames));
  });
}
void BM_MassMatrix_KDL(benchmark::State& state) {
  testing::KdlReference kdl(fixture().model);
  cycle(state, [&](const Vector7& q, const Vector7&) { benchmark::DoNotOptimize(kdl.mass_matrix(q)); });
}

void BM_Coriolis_exoservo(benchmark::State& state) {
  kinematics::Frames frames;
  cycle(state, [&](const Vector7& q, const Vector7& dq) {
    kinematics::forward_kinematics(fixture().model, q, frames);
    benchmark::DoNotOptimize(kinematics::coriolis_torque(fixture().model, frames, dq));
  });
}
void BM_Coriolis_KDL(benchmark::State& state) {
  testing::KdlReference kdl(fixture().model);
  cycle(state, [&](const Vector7& q, const Vector7& dq) { benchmark::DoNotOptimize(kdl.coriolis(q, dq)); });
}

void BM_Gravity_exoservo(benchmark::State& state) {
  kinematics::Frames frames;
  cycle(state, [&](const Vector7& q, const Vector7&) {
    kinematics::forward_kinematics(fixture().model, q, frames);
    benchmark::DoNotOptimize(kinematics::gravity_torque(fixture().model, frames));
  });
}
void BM_Gravity_KDL(benchmark::State& state) {
  testing::KdlReference kdl(fixture().model);
  cycle(state, [&](const Vector7& q, const Vector7&) { benchmark::DoNotOptimize(kdl.gravity(q)); });
}

// The whole tick: M, C q̇, G, J, J̇ and the damped pseudo-inverse.
void BM_Tick_exoservo(benchmark::State& state) {
  kinematics::TickEvaluation tick;
  const kinematics::DampingPolicy policy;
  cycle(state, [&](const Vector7& q, const Vector7& dq) {
    kinematics::evaluate_tick(fixture().model, q, dq, policy, tick);
    benchmark::DoNotOptimize(tick);
  });
}
// KDL has no damped pseudo-inverse of its own; it gets exoservo's, on its own Jacobian.
void BM_Tick_KDL(benchmark::State& state) {
  testing::KdlReference kdl(fixture().model);
  testing::KdlQuantities out;
  kinematics::PseudoInverse<6> pinv;
  const kinematics::DampingPolicy policy;
  cycle(state, [&](const Vector7& q, const Vector7& dq) {
    kdl.evaluate(q, dq, out);
    kinematics::damped_pseudo_inverse<6>(out.J, policy, pinv);
    benchmark::DoNotOptimize(out);
    benchmark::DoNotOptimize(pinv);
  });
}

BENCHMARK(BM_ForwardKinematics_exoservo);
BENCHMARK(BM_ForwardKinematics_KDL);
BENCHMARK(BM_Jacobian_exoservo);
BENCHMARK(BM_Jacobian_KDL);
BENCHMARK(BM_MassMatrix_exoservo);
BENCHMARK(BM_MassMatrix_KDL);
BENCHMARK(BM_Coriolis_exoservo);
BENCHMARK(BM_Coriolis_KDL);
BENCHMARK(BM_Gravity_exoservo);
BENCHMARK(BM_Gravity_KDL);
// The conventional adaptive controller's regressor Y(q, q̇, q̇_r, q̈_r) (7 × 77) beside the inverse
// dynamics it generalises (one Newton–Euler pass), both after forward kinematics.
void BM_DynamicRegressor(benchmark::State& state) {
  kinematics::Frames frames;
  kinematics::DynamicRegressor Y;
  cycle(state, [&](const Vector7& q, const Vector7& dq) {
    kinematics::forward_kinematics(fixture().model, q, frames);
    kinematics::dynamic_regressor(frames, fixture().model.gravity, dq, 0.9 * dq, dq, Y);
    benchmark::DoNotOptimize(Y.data());
  });
}
void BM_InverseDynamics_exoservo(benchmark::State& state) {
  kinematics::Frames frames;
  cycle(state, [&](const Vector7& q, const Vector7& dq) {
    kinematics::forward_kinematics(fixture().model, q, frames);
    benchmark::DoNotOptimize(kinematics::inverse_dynamics(fixture().model, frames, dq, dq));
  });
}
BENCHMARK(BM_DynamicRegressor);
BENCHMARK(BM_InverseDynamics_exoservo);
BENCHMARK(BM_Tick_exoservo);
BENCHMARK(BM_Tick_KDL);

}  // namespace

BENCHMARK_MAIN();
