// The Cartesian live session: `robot-server --camera-stream` and `run --camera` on loopback, the
// loop closed through the rendered camera streamed as MJPEG (tests/apps/live_camera_test.cpp tests
// the camera path alone). Its own binary, labelled heavy: rendering, JPEG and the tracker beside
// a 2 kHz loop on two cores are more than a sanitizer build keeps up with, and live_camera_test
// covers the same code there.
#include <gtest/gtest.h>

#include "live_helpers.hpp"

namespace exoservo {
namespace {

using namespace testing;  // live_helpers.hpp, cli_run.hpp

// A short reach (5 cm forward and back) from the reaching exercise's rest posture.
std::string short_reach(const std::string& dir) {
  std::filesystem::create_directories(dir);
  const std::string path = dir + "/short-reach.yaml";
  std::ofstream(path) << "name: short-reach\ndescription: \"5 cm forward and back, for the live tests\"\n"
                         "space: cartesian\ntask: position\nrest_deg: [30, 30, 0, 90, 0, -5, 0]\n"
                         "max_speed_m_s: 0.08\ndwell_s: 0.3\nrepetitions: 1\ntargets:\n"
                         "  - {name: A, offset_m: [0.05, 0.0, 0.0]}\n";
  return path;
}

// The URL of the server's camera, from its banner.
std::string camera_url(const Background& server) {
  const std::string out = server.out();
  const std::size_t at = out.find("camera at ");
  if (at == std::string::npos) return "";
  const std::size_t end = out.find(' ', at + 10);
  return out.substr(at + 10, end - at - 10);
}

TEST(LiveSession, ACartesianSessionClosesTheLoopThroughTheServersCamera) {
  const std::string dir = fresh_dir("live_cartesian");
  const std::string exercise = short_reach(dir);
  const std::string port = std::to_string(free_port());
  Background server("robot-server --quiet --duration 90 --camera-stream 0 --start-deg 30,30,0,90,0,-5,0 --port " +
                        port + kRelaxedServer,
                    dir + "/server");
  await_listening(server);
  const std::string url = camera_url(server);
  ASSERT_EQ(url.rfind("http://127.0.0.1:", 0), 0u) << server.out();
  const CliRun r = run("run --quiet" + kRelaxedRun + " --robot udp://127.0.0.1:" + port + " --camera " + url +
                       " --exercise " + exercise + " --controller adaptive-tde --out " + dir + "/out --record " + dir +
                       "/rec");
  ASSERT_EQ(r.exit_code, 0) << r.out << r.err;
  const nlohmann::json m = read_json(dir + "/out/metrics.json");
  EXPECT_EQ(m["live"]["stop_cause"], "the exercise finished");
  EXPECT_FALSE(m["safety"]["stopped"].get<bool>());
  EXPECT_TRUE(m["cartesian"].is_object()) << m.dump(1);
  // The camera ran at its rate and the tracker kept up: nearly every frame measured and a pose
  // (the hand faces the camera on this path, as in `sim`).
  const nlohmann::json& camera = m["live"]["camera"];
  EXPECT_GT(camera["frames"].get<double>(), 50.0);
  EXPECT_GE(camera["detections"].get<double>(), 0.9 * camera["frames"].get<double>());
  EXPECT_TRUE(camera["ended"].get<std::string>().empty());
  // The loop closed on the camera: the measured hand stayed near its reference (the session's
  // tracking-error bound of 50 mm never stopped it; `sim` holds reaching to about a millimetre as
  // measured, docs/results.md): a fifth of that bound, RMS, is a check that it tracks at all.
  EXPECT_LT(m["cartesian"]["rms_error_measured_m"].get<double>(), 0.010) << m["cartesian"].dump(1);

  const CliRun check = run("dataset check " + dir + "/rec");
  EXPECT_EQ(check.exit_code, 0) << check.out << check.err;
  std::size_t images = 0;
  for (const auto& e : std::filesystem::directory_iterator(dir + "/rec/cam0/data")) {
    images += e.path().extension() == ".png" ? 1 : 0;
  }
  EXPECT_GT(images, 50u);
  const CliRun replay = run("replay " + dir + "/rec --quiet --out " + dir + "/replay");
  ASSERT_EQ(replay.exit_code, 0) << replay.out << replay.err;
  const nlohmann::json rm = read_json(dir + "/replay/metrics.json");
  EXPECT_GE(rm["replay"]["detection_rate"].get<double>(), 0.9) << rm["replay"].dump(1);
  server.signal(SIGINT);
  EXPECT_EQ(server.wait(), 0);
}

}  // namespace
}  // namespace exoservo
