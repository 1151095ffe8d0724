// Deterministic random joint states for property tests.
#pragma once

#include <random>

#include "exoservo/kinematics/robot_model.hpp"

namespace exoservo::testing {

class RandomState {
 public:
  explicit RandomState(unsigned seed = 12345) : rng_(seed) {}

  /// Uniform inside the model's joint workspace.
  core::Vector7 configuration(const kinematics::RobotModel& model) {
    core::Vector7 q;
    for (int i = 0; i < core::kDof; ++i) {
      const auto& l = model.joints[static_cast<std::size_t>(i)].limits;
      q[i] = std::uniform_real_distribution<double>(l.lower, l.upper)(rng_);
    }
    return q;
  }
  /// Uniform in [-scale, scale] per joint.
  core::Vector7 vector(double scale) {
    core::Vector7 v;
    for (int i = 0; i < core::kDof; ++i) {
      v[i] = std::uniform_real_distribution<double>(-scale, scale)(rng_);
    }
    return v;
  }
  double uniform(double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(rng_); }

 private:
  std::mt19937 rng_;
};

}  // namespace exoservo::testing
