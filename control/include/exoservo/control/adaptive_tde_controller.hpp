// Adaptive visual tracking with time delay estimation (Brahmi et al. 2018, eqs. 10–27):
//   ẋ_r = ẋ_d − β e_x (10), ẍ_r = ẍ_d − β ė̂_x (11), ŝ_x = Ĵ q̇ − ẋ_r (13, 21)
//   η̇_r = Ĵ⁺ ẋ_r + N ν (15, plus the null-space posture term), η̈_r its derivative (16)
//   s = q̇ − η̇_r (17)
//   U = −Ĵᵀ (k1 e_x + k2 ė̂_x + k3 ŝ_x) + η̈_r − f − Ĥ − ε̂ (23), τ = M0 U (27)
//   Ĥ by TDE (24), ε̂ recursive (25, sign corrected, with forgetting), γ̂ adapted (22, sign
//   corrected; the filter fed the camera's samples, its tracking term the camera's own error)
// with Ĵ the Jacobian of the estimated kinematics (the tick's adaptive::EstimatedKinematics)
// expressed in the camera frame through the calibrated camera rotation. update() is the control
// law, step by step as the paper numbers it; adapt() is eq. (22), run after the command is sent.
//
// Dimensions. k1, k2, k3 act on task-space vectors (e_x, ė̂_x, ŝ_x), so they are m×m with m the
// task's dimension (3 for the hand position, 6 for its pose). §4.1's "k3 = 18 I_{7×7}" cannot
// multiply the 6-D ŝ_x of eq. (23); it is read as 18 I_m, which is also what the Lyapunov
// derivation (33: −ŝ_xᵀ k3 ŝ_x) uses. The other reading, k3 as joint-space damping on s (which
// then also damps Ĵ's null space), is the option AdaptiveTdeGains::k3_joint_space
// (`k3_space: joint` in a controller file); docs/results.md compares the two.
//
// Redundancy. The arm has 7 joints: the 6-D task leaves one degree (the elbow's swivel about the
// shoulder–wrist line), the 3-D task four. ν = k_n (q_posture − q), projected by N = I − Ĵ⁺Ĵ,
// pulls the free degrees toward the exercise's rest posture, a human-like one, so they do not
// drift; in the 6-D task its projection is exactly the swivel.
#pragma once

#include "exoservo/adaptive/filtered_regressor.hpp"
#include "exoservo/adaptive/kinematic_adaptation.hpp"
#include "exoservo/adaptive/time_delay_estimation.hpp"
#include "exoservo/control/held_camera_sample.hpp"
#include "exoservo/control/cartesian_exercise.hpp"
#include "exoservo/control/controller.hpp"
#include "exoservo/kinematics/pseudo_inverse.hpp"

namespace exoservo::control {

/// The law's gains. No defaults: the shipped controller files (config/controllers/adaptive-tde*.yaml)
/// are the one place they are set, with the paper's §4.1 values beside the ones used and why.
struct AdaptiveTdeGains {
  double k1 = 0.0;
  double k2 = 0.0;
  double k3 = 0.0;
  double beta = 0.0;
  double k4 = 0.0;                  ///< 0: no recursive action ("adaptive-tde-norec")
  double k4_forgetting_time = 0.0;  ///< τ of ε̂'s forgetting, s (0: eq. 25 as printed)
  Vector5 k_f = Vector5::Zero();
  double lambda = 0.0;  ///< Λ of the filter (6), 1/s: not given in the paper
  double tde_cutoff_hz = 0.0;
  double null_space_gain = 0.0;  ///< k_n, 1/s
  /// M̄ of τ = M̄ U (27) and f = M̄⁻¹(...) is the nominal M0 plus this fraction of the motors'
  /// reflected rotor inertia (catalogue values, AdaptiveTdeConfig::armature).
  double armature_fraction = 0.0;
  /// U(t − t_d) of eq. (24): the torque the supervisor sent (after its limits) through M̄⁻¹, or
  /// (false) the law's own command, which learns a clipping limiter as part of H
  /// (time_delay_estimation.hpp). The shipped files say true; a file without the key keeps the
  /// meaning it had before (false), so a recording's copy replays as it ran.
  bool tde_on_sent_torque = false;
  /// Where k3 acts in (23): on the task's ŝ_x through Ĵᵀ (false: the reading above), or on the
  /// joints' sliding vector s as a 7×7 k3 I (true: §4.1's "k3 = 18 I_{7×7}" read literally, which
  /// also damps s in Ĵ's null space, where eq. 25 alone would integrate it).
  bool k3_joint_space = false;
  kinematics::DampingPolicy damping{1e-3, 0.02};
};

struct AdaptiveTdeConfig {
  std::string name = "adaptive-tde";
  AdaptiveTdeGains gains;
  CartesianTask task = CartesianTask::kPosition;
  Vector5 gamma_lower = Vector5::Zero();
  Vector5 gamma_upper = Vector5::Zero();
  Vector7 q_posture = Vector7::Zero();
  Vector7 armature = Vector7::Zero();  ///< the robot file's reflected rotor inertia, kg·m²
  double dt = 0.0005;
};

class AdaptiveTdeController final : public Controller {
 public:
  /// `nominal` supplies the starting γ̂ (its upper-arm and forearm lengths and tool offset); M0, C0
  /// and G0 come from the tick's estimated model. Throws InputError on non-positive gains or bounds
  /// that exclude the start.
  AdaptiveTdeController(const NominalModel& nominal, AdaptiveTdeConfig config);
  const std::string& name() const noexcept override { return config_.name; }
  TaskSpace space() const noexcept override { return TaskSpace::kCartesian; }
  void reset(const ControlInput& input, const adaptive::EstimatedKinematics& model) noexcept override;
  ControlStatus update(const ControlInput& input, const adaptive::EstimatedKinematics& model,
                       Vector7& tau) noexcept override;
  ControlStatus adapt(const ControlInput& input, const adaptive::EstimatedKinematics& model, bool command_applied,
                      Vector5& gamma) noexcept override;
  AdaptiveDiagnostics diagnostics() const noexcept override;
  void set_posture(const Vector7& q_posture) noexcept { config_.q_posture = q_posture; }

 private:
  template <int M>
  ControlStatus control_law(const ControlInput& in, const adaptive::EstimatedKinematics& model, Vector7& tau) noexcept;

  AdaptiveTdeConfig config_;
  Vector7 armature_extra_;  // the fraction of the rotor inertia added to M0's diagonal
  adaptive::FilteredRegressor filter_;
  adaptive::KinematicAdaptation adaptation_;
  adaptive::TimeDelayEstimator tde_;
  adaptive::RecursiveErrorEstimator recursive_;
  HeldCameraSample sample_;  // the camera sample the filter holds
  // The Cholesky factor of the last tick's M̄ (lower triangle; Eigen::LLT's storage), for its
  // applied U.
  core::Matrix7 M0_previous_factor_ = core::Matrix7::Identity();
  Vector7 U_previous_ = Vector7::Zero();
  Vector7 f_previous_ = Vector7::Zero();
  double manipulability_ = 0.0;
};

}  // namespace exoservo::control
