// Everything one controller tick needs from the model, evaluated in a single pass that shares
// forward kinematics: M, C q̇, G, J, J̇ and the damped pseudo-inverse of J.
#pragma once

#include "exoservo/kinematics/dynamics.hpp"
#include "exoservo/kinematics/jacobian.hpp"
#include "exoservo/kinematics/pseudo_inverse.hpp"

namespace exoservo::kinematics {

struct TickEvaluation {
  Frames frames;
  Matrix7 M;
  Vector7 coriolis;  ///< C(q, q̇) q̇
  Vector7 gravity;   ///< G(q)
  Matrix67 J;        ///< tool Jacobian
  Matrix67 J_dot;    ///< its time derivative
  PseudoInverse<6> J_pinv;
};

void evaluate_tick(const RobotModel& model, const Vector7& q, const Vector7& dq, const DampingPolicy& policy,
                   TickEvaluation& out) noexcept;

}  // namespace exoservo::kinematics
