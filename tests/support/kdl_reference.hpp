// The exoservo arm model rebuilt as an Orocos KDL chain, so every quantity can be cross-checked
// against (and timed beside) an independent implementation.
#pragma once

#include <memory>

#include "exoservo/kinematics/robot_model.hpp"

namespace exoservo::testing {

struct KdlQuantities {
  core::Isometry3 T_base_tool;
  core::Matrix67 J;
  core::Matrix67 J_dot;
  core::Matrix7 M;
  core::Vector7 coriolis;  // C q̇
  core::Vector7 gravity;
};

class KdlReference {
 public:
  explicit KdlReference(const kinematics::RobotModel& model);
  ~KdlReference();
  KdlReference(const KdlReference&) = delete;
  KdlReference& operator=(const KdlReference&) = delete;

  core::Isometry3 tool_pose(const core::Vector7& q);
  core::Matrix67 jacobian(const core::Vector7& q);
  core::Matrix67 jacobian_derivative(const core::Vector7& q, const core::Vector7& dq);
  core::Matrix7 mass_matrix(const core::Vector7& q);
  core::Vector7 coriolis(const core::Vector7& q, const core::Vector7& dq);
  core::Vector7 gravity(const core::Vector7& q);
  /// Everything a controller tick needs, as tick_evaluation.hpp's evaluate_tick computes it with exoservo's primitives.
  void evaluate(const core::Vector7& q, const core::Vector7& dq, KdlQuantities& out);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace exoservo::testing
