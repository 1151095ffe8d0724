// metrics.json's live.stop_cause (live/live_pacer.hpp): the first event that stopped the
// session names it, unless the link was lost or the robot's watchdog braked it.
#include <gtest/gtest.h>

#include "exoservo/control/supervisor.hpp"
#include "exoservo/live/live_pacer.hpp"
#include "models.hpp"

namespace exoservo::live {
namespace {

using control::SafetyEventKind;

TEST(StopCause, IsTheFirstStopUnlessTheLinkWasLostOrTheRobotBraked) {
  const kinematics::RobotModel model = testing::shipped_robot();
  LiveLoopLog f;
  {
    control::SafetySupervisor supervisor(model, control::SupervisorLimits{});
    f.finished = true;
    EXPECT_EQ(stop_cause(f, supervisor, false), "the exercise finished");
  }
  f.finished = false;
  // The supervisor stopped the session, then the operator pressed Ctrl-C during its hold.
  control::SafetySupervisor supervisor(model, control::SupervisorLimits{});
  supervisor.request_stop(0.1, SafetyEventKind::kTorqueLimit, 3, 45.0, 15.0);
  supervisor.request_stop(0.2, SafetyEventKind::kOperatorStop);
  f.operator_stop = true;
  EXPECT_EQ(stop_cause(f, supervisor, false), "the safety supervisor");
  // The other way round, the stop is the operator's.
  control::SafetySupervisor operator_first(model, control::SupervisorLimits{});
  operator_first.request_stop(0.1, SafetyEventKind::kOperatorStop);
  operator_first.request_stop(0.2, SafetyEventKind::kTorqueLimit, 3, 45.0, 15.0);
  EXPECT_EQ(stop_cause(f, operator_first, false), "operator stop (SIGINT/SIGTERM)");
  // A braked robot or a lost link is what the operator must know, whatever came before.
  EXPECT_EQ(stop_cause(f, supervisor, true), "the robot's watchdog braked it");
  f.link_lost = true;
  EXPECT_EQ(stop_cause(f, supervisor, true), "the robot's state stopped arriving");
}

}  // namespace
}  // namespace exoservo::live
