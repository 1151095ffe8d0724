#include "exoservo/control/reference_generator.hpp"

namespace exoservo::control {

void ReferenceGenerator::on_change(PhaseMachine::Change change, SessionPhase phase, const Isometry3& T_hat,
                                   const Vector7& q, double lag) noexcept {
  if (change == PhaseMachine::Change::kLawTakesOver) {
    x0_ = T_hat.translation();
    R0_ = T_hat.linear();
  }
  if (change == PhaseMachine::Change::kPathStarts ||
      (change == PhaseMachine::Change::kLawTakesOver && phase == SessionPhase::kExercising)) {
    path_start_lag_ = lag;
  } else if (change == PhaseMachine::Change::kCameraLost) {
    q_hold_ = q;
  }
}

void ReferenceGenerator::fill(ControlInput& in, const TherapyTask& task, const PhaseMachine& phases,
                              const TaskClock& clock, const Matrix3& R_cam_base) const noexcept {
  const double rate = clock.rate();
  const double rate_dot = clock.rate_dot();
  if (!task.is_cartesian()) {
    const TrajectorySample r = task.joint_sample(in.state.t - clock.lag());
    in.joint_reference = {r.q, rate * r.dq, rate * rate * r.ddq + rate_dot * r.dq};
    return;
  }
  in.joint_reference.q = q_hold_;
  CartesianReference& ref = in.cartesian_reference;
  ref.x = x0_;
  ref.R = R0_;
  const double t0 = path_t0(task, phases);
  const bool exercising = phases.phase() == SessionPhase::kExercising;
  const Matrix3& R = R_cam_base;  // the path's offsets are in the base frame: mapped once, here
  if (exercising) {
    const PathSample<3> p = task.path_sample(in.state.t - clock.lag() - t0);
    ref.x = x0_ + R * p.q;
    ref.dx = rate * (R * p.dq);
    ref.ddx = R * (rate * rate * p.ddq + rate_dot * p.dq);
  }
  in.camera.x_reference = x0_;
  if (exercising && in.camera.anchor != nullptr && in.camera.anchor->t_capture > phases.exercise_start()) {
    const double t_capture = in.camera.anchor->t_capture;
    in.camera.x_reference += R * task.path_sample(t_capture - clock.lag_at(t_capture) - t0).q;
  }
}

}  // namespace exoservo::control
