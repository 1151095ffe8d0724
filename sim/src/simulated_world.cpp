#include "exoservo/sim/simulated_world.hpp"

#include "exoservo/kinematics/jacobian.hpp"
#include "exoservo/kinematics/swivel_angle.hpp"

namespace exoservo::sim {

SimulatedWorld::SimulatedWorld(WorldTruth truth, const PlantConfig& plant, const Subject& subject, double dt,
                               const core::Vector7& q0, CameraRigConfig camera,
                               const vision::CameraModel& tracker_camera, double ideal_scale, std::uint64_t seed,
                               std::size_t reserve_ticks)
    : world_(std::move(truth)),
      base_reference_(world_.T_cam_base.inverse(), world_.R_cam_base_loop),
      plant_(world_.model, plant, subject, dt, q0, seed),
      camera_(std::move(camera), seed),
      clock_(dt) {
  if (camera_.config().mode == CameraMode::kRendered) {
    camera_.use_tracker_intrinsics(tracker_camera);  // renders with the truth, measures with the file
  } else {
    camera_.set_ideal_scale(ideal_scale);
  }
  if (plant.cuff) {
    cuff_.emplace(CuffParameters{plant.cuff_mass_kg, plant.cuff_stiffness_n_per_m, plant.cuff_damping_ratio}, dt);
    kinematics::forward_kinematics(world_.model, plant_.true_position(), frames_);
    cuff_->reset(frames_.T_base_tool.translation(), world_.model.gravity);
  }
  truth_.reserve(reserve_ticks);
}

bool SimulatedWorld::await_next_tick(const control::TickRecord& done) {
  core::TruthSample s;
  s.t = done.t;
  s.q = plant_.true_position();
  s.dq = plant_.true_velocity();
  kinematics::forward_kinematics(world_.model, s.q, frames_);
  const core::Isometry3 T_base_ee = frames_.T_base_tool;
  s.swivel_rad = kinematics::swivel_angle(frames_, world_.model.gravity);
  core::Isometry3 T_base_tags = T_base_ee;  // where the camera sees the hand
  if (cuff_) {
    // The cuff and the arm pull on each other through this tick (both explicit: the cuff rings at
    // tens of hertz, the tick resolves it, docs/simulation.md).
    const core::Vector3 x_hand = T_base_ee.translation();
    const core::Matrix67 J = kinematics::tool_jacobian(frames_);
    const core::Vector3 v_hand = J.topRows<3>() * s.dq;
    T_base_tags.translation() = cuff_->position();
    const core::Vector3 pull = cuff_->force_on_hand(x_hand, v_hand);
    plant_.set_applied_torque(J.topRows<3>().transpose() * pull);
    cuff_->advance(x_hand, v_hand, world_.model.gravity);
  }
  camera_.capture(done.t, T_base_tags);
  if (link_ != nullptr) {
    link_->before_step(done.t);
  }
  plant_.advance();
  s.tau_joint = plant_.joint_torque();
  s.T_cam_tool = world_.T_cam_base * T_base_ee;
  if (world_.cartesian) {
    s.x = world_.T_cam_base * T_base_ee.translation();  // the true pose in the true camera frame
    s.x_ref = done.x_ref;
    s.orientation_error_rad =
        Eigen::AngleAxisd(world_.T_cam_base.linear() * T_base_ee.linear() * done.R_ref.transpose()).angle();
    s.x_base = T_base_ee.translation();
    s.x_ref_base = base_reference_(done);
  } else {
    s.x = T_base_ee.translation();
    kinematics::forward_kinematics(world_.model, done.q_ref, frames_);
    s.x_ref = frames_.T_base_tool.translation();  // where the reference puts the true tool
    s.x_base = s.x;
    s.x_ref_base = s.x_ref;
  }
  truth_.push_back(s);
  if (truth_sink_) {
    truth_sink_(s);
  }
  clock_.advance();
  if (link_ != nullptr) {
    link_->after_step(clock_.now());
  }
  camera_.deliver(clock_.now(), mailbox_);
  // The supervisor's stop sequence over (decelerate, hold), the session ends, as `run` ends it and
  // brakes the robot: nothing after it is the controller's doing.
  return done.safety != control::SafetyState::kStopped;
}

}  // namespace exoservo::sim
