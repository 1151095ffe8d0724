// The model quantities a controller tick needs, evaluated in one pass over one forward kinematics:
// M, C q̇, G, J, J̇ and the damped pseudo-inverse of J. Not the loop's (adaptive::
// EstimatedKinematics evaluates what the tick uses): the tests' and the benchmarks' whole of the
// library's primitives, timed and allocation-counted beside Orocos KDL's (kdl_reference.hpp).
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

inline void evaluate_tick(const RobotModel& model, const Vector7& q, const Vector7& dq, const DampingPolicy& policy,
                          TickEvaluation& out) noexcept {
  forward_kinematics(model, q, out.frames);
  out.M = mass_matrix(model, out.frames);
  out.coriolis = coriolis_torque(model, out.frames, dq);
  out.gravity = gravity_torque(model, out.frames);
  out.J = tool_jacobian(out.frames);
  out.J_dot = tool_jacobian_derivative(out.frames, dq);
  damped_pseudo_inverse<6>(out.J, policy, out.J_pinv);
}

}  // namespace exoservo::kinematics
