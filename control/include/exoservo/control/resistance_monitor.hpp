// Resistance and spasticity detection from the time-delay estimate of the unknown dynamics.
//
// The TDE of seed 001 (eq. 24) takes the unknown part H of the arm's dynamics as what the
// measured motion leaves of the torque applied one tick ago. Eq. 24's Ĥ is an acceleration; as a
// torque on the nominal model (−M̄ Ĥ, with the known part f of eq. 3 the nominal C̄ q̇ + Ḡ), that
// part is ρ = τ − M̄(q) q̈ − C̄(q, q̇) q̇ − Ḡ(q), τ the torque applied: what the arm and the patient
// push back with beyond the nominal model (friction, the model's errors, the passive arm — and a
// patient resisting, or a spastic catch). Every controller gets it, not only adaptive-tde: it is
// computed here from the state alone and the torque applied; the supervisor gives it the torque
// it sent the tick before (what the drive applies, a tick late, to within its 0.5 ms current
// loop, and to within the drive check's tolerance of what the robot reports).
//
// Like the TDE's, q̈ is never a second difference: q, q̇ and τ go through one first-order low-pass
// each, and the filtered acceleration is the filtered velocity's exact derivative, (q̇ − q̇_f)/T_f.
// With all three filtered alike, ρ is (to first order) the low-passed residual itself.
//
// Some joint's |ρ| above its threshold for `sustain_time` pauses the exercise; every joint's below
// for `resume_time` resumes it. Either way a change shorter than `glitch_time` (50 ms) is not
// one: an encoder count flipping under the hold spikes ρ for 10–20 ms, and a patient's push may
// dip for as long. (The hysteresis is in time, 0.15 s to pause and a whole second to resume, not
// in level: a level below the threshold would keep a stiff arm paused, whose passive spring and
// the disturbance it feels, held still, come within 1.3× of it.) Pauses add up to at most `pause_budget` per session: the next, or a pause that would
// outlast it, stops the session (the resistance did not subside). Real-time safe.
#pragma once

#include <limits>

#include "exoservo/core/types.hpp"
#include "exoservo/kinematics/forward_kinematics.hpp"
#include "exoservo/kinematics/robot_model.hpp"

namespace exoservo::control {

using core::Vector7;

struct ResistanceLimits {
  /// |ρ| per joint above which the patient resists, N·m; measured over the shipped subjects,
  /// exercises and controllers (docs/safety.md, "Resistance"). A session file's `resistance_nm`
  /// may set up to 1000 N·m, far beyond any drive: the joint is then never paused for.
  Vector7 threshold = (Vector7() << 6, 10, 4, 4.4, 2, 1.5, 1.5).finished();
  double sustain_time = 0.15;    ///< s above the threshold before the pause
  double resume_time = 1.0;      ///< s subsided before the exercise resumes
  double glitch_time = 0.05;     ///< s: a crossing of the threshold undone within this is ignored
  double pause_budget = 10.0;    ///< s of pauses a session may have (at most 60); beyond, it stops
  double cutoff_hz = 3.0;        ///< the low-pass on q, q̇ and τ
  /// s between two estimates (and decisions): the filters take every state, ρ's Newton–Euler
  /// pass runs at 500 Hz, 160 times its 3 Hz band and 25 estimates within glitch_time.
  double period = 0.002;
};

class ResistanceMonitor {
 public:
  explicit ResistanceMonitor(const ResistanceLimits& limits) noexcept : limits_(limits) {}

  enum class Change { kNone, kPause, kResume, kExhausted };
  /// One fresh state (t, q, q̇, and τ as applied), the nominal model the estimate is taken on.
  /// Returns what changed at this state.
  Change update(const kinematics::RobotModel& nominal, const core::RobotState& s) noexcept;

  /// ρ, the unexplained joint torque, N·m; NaN until the filters have settled (and nothing is
  /// decided on it).
  const Vector7& estimate() const noexcept { return rho_; }
  bool paused() const noexcept { return paused_; }
  /// The joint and its |ρ| that caused the last pause; the length of the last pause once resumed.
  int joint() const noexcept { return joint_; }
  double value() const noexcept { return value_; }
  double last_pause() const noexcept { return last_pause_; }
  const ResistanceLimits& limits() const noexcept { return limits_; }

 private:
  Change decide(double t) noexcept;

  ResistanceLimits limits_;
  bool started_ = false;
  double last_t_ = 0.0;
  double t_start_ = 0.0;
  double last_estimate_t_ = -std::numeric_limits<double>::infinity();
  Vector7 q_f_ = Vector7::Zero();
  Vector7 dq_f_ = Vector7::Zero();
  Vector7 tau_f_ = Vector7::Zero();
  Vector7 rho_ = Vector7::Constant(std::numeric_limits<double>::quiet_NaN());
  kinematics::Frames frames_;
  bool paused_ = false;
  bool decided_ = false;       // the first decision (after the filters settled) has been taken
  bool above_ = false;         // some joint above its threshold at the last state
  double above_since_ = 0.0;   // since when above_ has held
  bool resisting_ = false;     // above_, with changes shorter than glitch_time ignored
  double level_since_ = 0.0;   // since when resisting_ has held (from the change's start)
  double pause_start_ = 0.0;
  double used_ = 0.0;
  double last_pause_ = 0.0;
  int joint_ = -1;
  double value_ = 0.0;
};

}  // namespace exoservo::control
