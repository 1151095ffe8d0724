#include "exoservo/control/therapy_task.hpp"

#include <cmath>

namespace exoservo::control {

TherapyTask TherapyTask::joint(const Exercise& exercise) {
  TherapyTask t;
  t.name_ = exercise.name;
  t.space_ = TaskSpace::kJoint;
  t.rest_ = exercise.rest;
  t.joints_.emplace(exercise_trajectory(exercise));
  t.moving_joints_ = control::moving_joints(exercise);
  t.calibration_plan_ = exercise.calibration;
  return t;
}

TherapyTask TherapyTask::cartesian(const CartesianExercise& exercise) {
  TherapyTask t;
  t.name_ = exercise.name;
  t.space_ = TaskSpace::kCartesian;
  t.cartesian_task_ = exercise.task;
  t.rest_ = exercise.rest;
  t.path_.emplace(cartesian_path(exercise));
  t.moving_joints_ = {0, 1, 2, 3, 4, 5, 6};
  return t;
}

double TherapyTask::duration() const noexcept {
  return joints_ ? joints_->duration() : path_ ? path_->duration() : 0.0;
}

std::int64_t TherapyTask::max_ticks(double settle_after, double cartesian_settle, double dt) const noexcept {
  if (is_cartesian()) {
    return static_cast<std::int64_t>(std::ceil((duration() + 2.0 * cartesian_settle + 5.0) / dt));
  }
  return static_cast<std::int64_t>(std::ceil((duration() + settle_after) / dt)) + 1;
}

TrajectorySample TherapyTask::joint_sample(double t) const noexcept {
  return joints_ ? joints_->sample(t) : TrajectorySample{rest_, Vector7::Zero(), Vector7::Zero()};
}

PathSample<3> TherapyTask::path_sample(double tau) const noexcept {
  return path_ ? path_->sample(tau) : PathSample<3>{};
}

std::vector<std::pair<double, double>> TherapyTask::moves() const {
  return joints_ ? joints_->moves() : path_ ? path_->moves() : std::vector<std::pair<double, double>>{};
}

TherapyTask load_therapy_task(const std::string& path, const kinematics::RobotModel& robot) {
  return exercise_space(path) == TaskSpace::kCartesian ? TherapyTask::cartesian(load_cartesian_exercise(path, robot))
                                                       : TherapyTask::joint(load_exercise(path, robot));
}

}  // namespace exoservo::control
