// session::load_session and make_session_tick: the one place a request becomes a session.
#include "exoservo/session/session.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <iterator>
#include <string>

#include "exoservo/calibration/calibration_file.hpp"
#include "exoservo/core/error.hpp"
#include "models.hpp"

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

// The tick is built on the placement it is handed (sim hands it its drawn one), whatever the
// loaded session believes.
TEST(LoadSession, TheTickIsBuiltOnThePlacementItIsHanded) {
  LoadedSession s = load_session(request_for("reaching"));
  core::Isometry3 placement = s.T_base_cam();
  placement.translation().x() += 0.01;
  const control::SessionTick tick = make_session_tick(s.loop, std::move(s.controller), placement);
  EXPECT_TRUE(tick.model().T_cam_base().isApprox(placement.inverse(), 1e-15));
  EXPECT_FALSE(tick.model().T_cam_base().isApprox(s.T_base_cam().inverse(), 1e-6));
}

// The lens and the placement: the session file's without a calibration; a calibration's (its
// placement, and the lens it was solved with) when one is given; --intrinsics over both.
TEST(LoadSession, TheLensAndThePlacementFollowTheirRule) {
  const LoadedSession plain = load_session(request_for("reaching"));
  EXPECT_TRUE(plain.lens_source.empty());
  EXPECT_EQ(plain.lens.fx, plain.file.camera.intrinsics.fx);
  EXPECT_TRUE(plain.T_base_cam().isApprox(plain.file.camera.T_base_cam, 0.0));

  calibration::CalibrationFile c;
  c.T_base_cam = plain.file.camera.T_base_cam;
  c.T_base_cam.translation() += core::Vector3(0.004, -0.002, 0.003);
  c.camera = plain.file.camera.intrinsics;
  c.camera->fx *= 1.02;
  c.intrinsics = "kinect-v1";
  c.dataset = "test";
  c.created = "2026-12-25T00:00:00Z";
  SessionRequest r = request_for("reaching");
  r.calibration = testing::write_temp_file("calibration", calibration::calibration_yaml(c));
  const LoadedSession calibrated = load_session(r);
  EXPECT_TRUE(calibrated.T_base_cam().isApprox(c.T_base_cam, 1e-12));
  EXPECT_NEAR(calibrated.lens.fx, c.camera->fx, 1e-9);
  EXPECT_NE(calibrated.lens_source.find("--calibration"), std::string::npos);

  r.intrinsics = "kinect-v1";
  const LoadedSession named = load_session(r);
  EXPECT_EQ(named.lens.fx, plain.file.camera.intrinsics.fx);
  EXPECT_NE(named.lens_source.find("--intrinsics"), std::string::npos);
}

// A lens of another image size than the session's camera, a calibration solved for another
// robot and a misspelt envelope in the subject file are refused before anything runs.
TEST(LoadSession, FilesThatDoNotFitTheSessionAreRefused) {
  const std::string shipped = testing::shipped_file("cameras", "kinect-v1");
  std::ifstream in(shipped);
  std::string camera((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  camera.replace(camera.find("image_width: 640"), 16, "image_width: 1280");
  SessionRequest small = request_for("reaching");
  small.intrinsics = testing::write_temp_file("small_camera", camera);
  try {
    load_session(small);
    ADD_FAILURE() << "a 1280-pixel lens was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("1280×480"), std::string::npos) << e.what();
  }

  calibration::CalibrationFile other;
  other.robot = "another-arm";
  other.intrinsics = "kinect-v1";
  other.dataset = "test";
  other.created = "2026-12-25T00:00:00Z";
  SessionRequest foreign = request_for("reaching");
  foreign.calibration = testing::write_temp_file("foreign_calibration", calibration::calibration_yaml(other));
  EXPECT_THROW(load_session(foreign), ConfigError);

  std::ifstream subject_in(testing::shipped_file("subjects", "s1"));
  std::string subject((std::istreambuf_iterator<char>(subject_in)), std::istreambuf_iterator<char>());
  subject += "\nenvelop:\n  max_hand_speed_m_s: 0.3\n";  // the therapist's limit, misspelt
  SessionRequest misspelt = request_for("elbow-flexion-slow");
  misspelt.subject = testing::write_temp_file("misspelt_subject", subject);
  EXPECT_THROW(load_session(misspelt), ConfigError);
}

}  // namespace
}  // namespace exoservo::session
