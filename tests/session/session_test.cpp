// session::load_session and make_session_tick: the one place a request becomes a session.
#include "exoservo/session/session.hpp"

#include <gtest/gtest.h>

#include "exoservo/core/error.hpp"
#include "exoservo/kinematics/regressor.hpp"

namespace exoservo::session {
namespace {

SessionRequest request_for(const std::string& exercise) {
  SessionRequest r;
  r.exercise = exercise;
  return r;
}

// Without --controller the task's own law runs: seed 001's adaptive-tde on a Cartesian task,
// seed 000's ctc on a joint one (before, `run` chose ctc whatever the task and refused reaching).
TEST(LoadSession, WithoutALawNamedTheTaskGetsItsOwn) {
  const LoadedSession reaching = load_session(request_for("reaching"));
  EXPECT_TRUE(reaching.loop.task.is_cartesian());
  EXPECT_EQ(reaching.controller->space(), control::TaskSpace::kCartesian);
  EXPECT_NE(reaching.files.controller.find("adaptive-tde.yaml"), std::string::npos);
  const LoadedSession elbow = load_session(request_for("elbow-flexion-slow"));
  EXPECT_FALSE(elbow.loop.task.is_cartesian());
  EXPECT_EQ(elbow.controller->space(), control::TaskSpace::kJoint);
  EXPECT_NE(elbow.files.controller.find("ctc.yaml"), std::string::npos);
}

// A law for the other kind of task is still refused, naming it.
TEST(LoadSession, ALawForTheOtherKindOfTaskIsRefused) {
  SessionRequest r = request_for("reaching");
  r.controller = "ctc";
  EXPECT_THROW(load_session(r), InputError);
}

// Without a calibration the loop believes the session file's placement and tracks with its lens;
// the tick is built on the placement it is handed, and on the nominal model's γ.
TEST(LoadSession, TheTickIsBuiltOnThePlacementItIsHanded) {
  LoadedSession s = load_session(request_for("reaching"));
  EXPECT_FALSE(s.calibration.has_value());
  EXPECT_TRUE(s.lens_source.empty());
  EXPECT_EQ(s.lens.fx, s.file.camera.intrinsics.fx);
  EXPECT_TRUE(s.T_base_cam().isApprox(s.file.camera.T_base_cam, 0.0));
  core::Isometry3 placement = s.T_base_cam();
  placement.translation().x() += 0.01;
  const control::SessionTick tick = make_session_tick(s.loop, std::move(s.controller), placement);
  EXPECT_TRUE(tick.model().T_cam_base().isApprox(placement.inverse(), 1e-15));
  EXPECT_EQ(tick.model().gamma(), kinematics::kinematic_parameters(s.loop.nominal.model));
  EXPECT_EQ(max_ticks(s.loop), control::session_max_ticks(s.loop.task, s.loop.tick, s.loop.supervisor));
}

}  // namespace
}  // namespace exoservo::session
