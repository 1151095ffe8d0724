// Both sides of the driver protocol on one thread in virtual time (MemoryChannel), and over real
// UDP sockets on loopback.
#include <gtest/gtest.h>

#include <chrono>
#include <thread>

#include "exoservo/core/clock.hpp"
#include "exoservo/core/error.hpp"
#include "exoservo/robotlink/memory_channel.hpp"
#include "exoservo/robotlink/robot_client.hpp"
#include "exoservo/robotlink/robot_endpoint.hpp"
#include "exoservo/robotlink/udp_socket.hpp"

namespace exoservo::robotlink {
namespace {

constexpr double kDt = 0.0005;

struct Link {
  Link() : channels(MemoryChannel::pair()), clock(kDt) {}
  std::pair<std::unique_ptr<MemoryChannel>, std::unique_ptr<MemoryChannel>> channels;
  core::VirtualClock clock;
  MemoryChannel& controller_side() { return *channels.first; }
  MemoryChannel& robot_side() { return *channels.second; }
};

// A state from the robot's end of the pair to the controller's (127.0.0.1:1).
void send_state(MemoryChannel& robot, std::uint64_t sequence) {
  StatePacket p;
  p.sequence = sequence;
  StateBytes bytes;
  encode(p, bytes);
  robot.send({kLoopback, 1}, bytes.data(), bytes.size());
}

TEST(RobotEndpoint, StartsBrakedAndTakesTorqueOnlyAfterAHold) {
  Link link;
  RobotEndpoint robot(link.robot_side());
  RobotClient client(link.controller_side(), link.robot_side().address(), link.clock);
  EXPECT_EQ(robot.poll(0.0).mode, CommandMode::kBrake);
  client.write(core::Vector7::Constant(1.0));
  EXPECT_EQ(robot.poll(0.0005).mode, CommandMode::kBrake);
  EXPECT_EQ(robot.counters().unarmed, 1u);
  client.send_mode(CommandMode::kHold);
  EXPECT_EQ(robot.poll(0.001).mode, CommandMode::kHold);
  client.write(core::Vector7::Constant(2.0));
  const RobotCommand c = robot.poll(0.0015);
  EXPECT_EQ(c.mode, CommandMode::kTorque);
  EXPECT_EQ(c.tau, core::Vector7::Constant(2.0));
}

TEST(RobotEndpoint, WatchdogBrakesOnceTheControllerHasBeenSilentLongerThanItsLimit) {
  Link link;
  RobotEndpoint robot(link.robot_side(), {0.010, 1.0});
  RobotClient client(link.controller_side(), link.robot_side().address(), link.clock);
  client.send_mode(CommandMode::kHold);
  robot.poll(0.0);
  client.write(core::Vector7::Constant(1.0));
  robot.poll(0.0005);  // the last command, at 0.5 ms
  int k = 2;
  for (; k < 100 && robot.poll(k * kDt).mode == CommandMode::kTorque; ++k) {
  }
  // Silent for 10 ms at tick 21 (10.0 ms after 0.5 ms): not yet beyond; at tick 22 it is.
  EXPECT_EQ(k, 22);
  ASSERT_EQ(robot.brake_count(), 1u);
  EXPECT_NEAR(robot.brake(0).silent_for, 0.0105, 1e-12);
  EXPECT_TRUE(robot.faults() & fault::kWatchdog);
  // Disarmed: torque is refused until a hold re-arms it, which also clears the fault.
  client.write(core::Vector7::Constant(1.0));
  EXPECT_EQ(robot.poll(0.1).mode, CommandMode::kBrake);
  client.send_mode(CommandMode::kHold);
  EXPECT_EQ(robot.poll(0.1005).mode, CommandMode::kHold);
  EXPECT_EQ(robot.faults(), 0u);
  EXPECT_EQ(robot.counters().watchdog_brakes, 1u);
}

TEST(RobotEndpoint, ABrakeDisarmsTheRobot) {
  Link link;
  RobotEndpoint robot(link.robot_side());
  RobotClient client(link.controller_side(), link.robot_side().address(), link.clock);
  client.send_mode(CommandMode::kHold);
  client.write(core::Vector7::Constant(1.0));
  EXPECT_EQ(robot.poll(0.0).mode, CommandMode::kTorque);
  client.send_mode(CommandMode::kBrake);
  client.write(core::Vector7::Constant(1.0));  // the session's end, then a stray torque
  EXPECT_EQ(robot.poll(0.0005).mode, CommandMode::kBrake);
  EXPECT_EQ(robot.counters().unarmed, 1u);
}

TEST(RobotEndpoint, ANewOwnerMustArmTheRobotItself) {
  UdpSocket robot_socket({kLoopback, 0});
  UdpSocket first({kLoopback, 0});
  UdpSocket second({kLoopback, 0});
  RobotEndpoint robot(robot_socket, {0.010, 1.0});
  core::VirtualClock clock(kDt);
  RobotClient a(first, robot_socket.local(), clock);
  RobotClient b(second, robot_socket.local(), clock);
  a.send_mode(CommandMode::kHold);
  a.write(core::Vector7::Constant(1.0));
  ASSERT_TRUE(robot_socket.wait(1.0));
  std::this_thread::sleep_for(std::chrono::milliseconds(20));  // both datagrams on loopback
  EXPECT_EQ(robot.poll(0.0).mode, CommandMode::kTorque);
  // a falls silent; after the release time b sends torque without a hold: refused.
  b.write(core::Vector7::Constant(2.0));
  ASSERT_TRUE(robot_socket.wait(1.0));
  EXPECT_EQ(robot.poll(2.0).mode, CommandMode::kBrake);  // a's silence braked it; b is not armed
  EXPECT_EQ(robot.controller(), second.local());
  EXPECT_EQ(robot.counters().unarmed, 1u);
  b.send_mode(CommandMode::kHold);
  b.write(core::Vector7::Constant(2.0));
  ASSERT_TRUE(robot_socket.wait(1.0));
  std::this_thread::sleep_for(std::chrono::milliseconds(20));
  const RobotCommand c = robot.poll(2.001);
  EXPECT_EQ(c.mode, CommandMode::kTorque);
  EXPECT_EQ(c.tau, core::Vector7::Constant(2.0));
}

TEST(RobotEndpoint, RefusesStaleCorruptAndNonFiniteCommands) {
  Link link;
  RobotEndpoint robot(link.robot_side());
  const Endpoint to = link.robot_side().address();
  const auto send = [&](const CommandPacket& p, bool corrupt = false) {
    CommandBytes b;
    encode(p, b);
    if (corrupt) b[30] ^= 0x10;
    link.controller_side().send(to, b.data(), b.size());
  };
  send({5, 0, core::Vector7::Zero(), CommandMode::kHold});
  send({6, 0, core::Vector7::Constant(1.0), CommandMode::kTorque});
  send({4, 0, core::Vector7::Constant(9.0), CommandMode::kTorque});  // older than 6
  send({7, 0, core::Vector7::Constant(9.0), CommandMode::kTorque}, true);
  core::Vector7 nan = core::Vector7::Zero();
  nan[2] = std::numeric_limits<double>::quiet_NaN();
  send({8, 0, nan, CommandMode::kTorque});
  const RobotCommand c = robot.poll(0.0);
  EXPECT_EQ(c.tau, core::Vector7::Constant(1.0));
  EXPECT_EQ(robot.counters().out_of_order, 1u);
  EXPECT_EQ(robot.counters().corrupt, 2u);
  EXPECT_TRUE(robot.faults() & fault::kNonFinite);
}

TEST(RobotClient, CountsLossDuplicatesReorderingLatenessAndCorruption) {
  Link link;
  MemoryChannel& robot = link.robot_side();
  RobotClient client(link.controller_side(), robot.address(), link.clock);
  send_state(robot, 1);
  client.read();
  send_state(robot, 2);
  send_state(robot, 2);  // duplicate
  client.read();
  send_state(robot, 4);  // 3 overtaken
  client.read();
  send_state(robot, 3);  // arrives after 4: reordered, so not lost
  client.read();
  client.read();         // nothing new: a stale tick
  send_state(robot, 6);  // 5 never comes
  send_state(robot, 7);  // 6 missed its tick
  StateBytes corrupt;
  StatePacket p;
  p.sequence = 8;
  encode(p, corrupt);
  corrupt[50] ^= 1;
  robot.send(link.controller_side().address(), corrupt.data(), corrupt.size());
  client.read();
  const ClientCounters& c = client.counters();
  EXPECT_EQ(client.last_state().sequence, 7u);
  EXPECT_EQ(c.states, 5u);  // 1, 2, 4, 6, 7
  EXPECT_EQ(c.duplicates, 1u);
  EXPECT_EQ(c.reordered, 1u);
  EXPECT_EQ(c.lost, 1u);  // 5
  EXPECT_EQ(c.late, 1u);  // 6
  EXPECT_EQ(c.corrupt, 1u);
  EXPECT_EQ(c.stale_ticks, 2u);  // the read that found only 3, and the empty one
}

TEST(RobotClient, LinkLostAfterTheStateTimeoutAndRoundTripMeasured) {
  Link link;
  RobotEndpoint robot(link.robot_side());
  RobotClient client(link.controller_side(), link.robot_side().address(), link.clock, {0.010, 16});
  client.send_mode(CommandMode::kHold);
  robot.poll(0.0);
  robot.publish(0.0, core::Vector7::Zero(), core::Vector7::Zero(), core::Vector7::Zero());
  link.clock.advance();  // the state is read one tick after the hold was sent
  client.read();
  ASSERT_EQ(client.round_trips().size(), 1u);
  EXPECT_DOUBLE_EQ(client.round_trips()[0], kDt);
  for (int k = 0; k < 20; ++k) {
    link.clock.advance();
    client.read();
    EXPECT_FALSE(client.link_lost()) << k;  // 10 ms and not beyond
  }
  link.clock.advance();
  client.read();
  EXPECT_TRUE(client.link_lost());
}

TEST(RobotClient, ConnectFailsClearlyWhenNoRobotAnswers) {
  auto [a, b] = MemoryChannel::pair();
  core::SteadyClock clock;
  RobotClient client(*a, b->address(), clock);
  try {
    client.connect(0.02);
    FAIL() << "connected to nothing";
  } catch (const DriverError& e) {
    EXPECT_NE(std::string(e.what()).find("no state from the robot at udp://127.0.0.1:2"), std::string::npos) << e.what();
  }
}

TEST(RobotClient, ConnectRefusesAnotherProtocolVersion) {
  auto [a, b] = MemoryChannel::pair();
  core::SteadyClock clock;
  RobotClient client(*a, b->address(), clock);
  StateBytes bytes;
  encode(StatePacket{}, bytes);
  bytes[4] = 3;
  b->send(a->address(), bytes.data(), bytes.size());
  try {
    client.connect(0.5);
    FAIL() << "connected to a version-3 robot";
  } catch (const DriverError& e) {
    EXPECT_NE(std::string(e.what()).find("speaks protocol version 3"), std::string::npos) << e.what();
  }
}

TEST(UdpUrl, ParsesAndRefusesClearly) {
  const Endpoint e = parse_udp_url("udp://127.0.0.1:47000", "--robot");
  EXPECT_EQ(e.address, kLoopback);
  EXPECT_EQ(e.port, 47000);
  EXPECT_EQ(parse_udp_url("udp://localhost:9", "--robot").address, kLoopback);
  EXPECT_EQ(parse_udp_url("udp://10.1.2.3:9", "--robot").to_string(), "10.1.2.3:9");
  for (const char* bad : {"tcp://127.0.0.1:1", "udp://127.0.0.1", "udp://robot.local:5", "udp://127.0.0.1:0",
                          "udp://127.0.0.1:70000", "udp://127.0.0.1:12a"}) {
    try {
      parse_udp_url(bad, "--robot");
      ADD_FAILURE() << bad;
    } catch (const InputError& err) {
      EXPECT_NE(std::string(err.what()).find(std::string("--robot ") + bad), std::string::npos) << err.what();
    }
  }
}

TEST(UdpSocket, ConnectsOverLoopbackAndDropsAnotherController) {
  UdpSocket robot_socket({kLoopback, 0});
  UdpSocket first({kLoopback, 0});
  UdpSocket second({kLoopback, 0});
  EXPECT_NE(robot_socket.local().port, 0);
  RobotEndpoint robot(robot_socket);
  core::SteadyClock clock;
  RobotClient owner(first, robot_socket.local(), clock);
  RobotClient intruder(second, robot_socket.local(), clock);
  owner.send_mode(CommandMode::kHold);
  ASSERT_TRUE(robot_socket.wait(1.0));
  robot.poll(0.0);
  ASSERT_TRUE(robot.has_controller());
  EXPECT_EQ(robot.controller(), first.local());
  intruder.send_mode(CommandMode::kBrake);
  ASSERT_TRUE(robot_socket.wait(1.0));
  EXPECT_EQ(robot.poll(0.001).mode, CommandMode::kHold);
  EXPECT_EQ(robot.counters().foreign, 1u);
  robot.publish(0.001, core::Vector7::Constant(0.5), core::Vector7::Zero(), core::Vector7::Zero());
  ASSERT_TRUE(first.wait(1.0));
  const core::RobotState s = owner.read();
  EXPECT_EQ(s.q, core::Vector7::Constant(0.5));
  EXPECT_FALSE(second.wait(0.05)) << "the state went to the owner only";
}

}  // namespace
}  // namespace exoservo::robotlink
