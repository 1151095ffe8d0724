#include "exoservo/kinematics/tick_evaluation.hpp"

namespace exoservo::kinematics {

void evaluate_tick(const RobotModel& model, const Vector7& q, const Vector7& dq, const DampingPolicy& policy,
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
