// What the live tests (two processes on loopback, on the wall clock) share: a free port, a
// process in the background, waiting for the server, short exercises, the relaxed watchdogs.
#pragma once

#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <csignal>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <thread>

#include "cli_run.hpp"
#include "exoservo/robotlink/udp_socket.hpp"

namespace exoservo::testing {

// A port free a moment ago (the OS's choice for port 0).
inline std::uint16_t free_port() {
  const robotlink::UdpSocket probe({robotlink::kLoopback, 0});
  return probe.local().port;
}

// A process in the background, its output in files; waited for (or killed) by the test.
class Background {
 public:
  Background(const std::string& args, const std::string& stem) : out_(stem + ".out"), err_(stem + ".err") {
    pid_ = fork();
    if (pid_ == 0) {
      const std::string command = std::string("exec ") + EXOSERVO_BINARY + " " + args + " >" + out_ + " 2>" + err_;
      execl("/bin/sh", "sh", "-c", command.c_str(), static_cast<char*>(nullptr));
      _exit(127);
    }
  }
  ~Background() {
    if (pid_ > 0 && !waited_) {
      kill(pid_, SIGKILL);
      wait();
    }
  }
  void signal(int sig) const { kill(pid_, sig); }
  int wait() {
    int status = 0;
    waitpid(pid_, &status, 0);
    waited_ = true;
    return WIFEXITED(status) ? WEXITSTATUS(status) : -WTERMSIG(status);
  }
  std::string out() const { return slurp(out_); }
  std::string err() const { return slurp(err_); }

 private:
  pid_t pid_ = -1;
  bool waited_ = false;
  std::string out_;
  std::string err_;
};

// Waits until the server has printed its banner (it is listening).
inline void await_listening(const Background& server) {
  for (int i = 0; i < 200 && server.out().find("Ctrl-C to stop") == std::string::npos; ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(25));
  }
  ASSERT_NE(server.out().find("Ctrl-C to stop"), std::string::npos) << server.err();
}

// Waits until the server applies a controller's torque, then half a second more: mid-session.
inline void await_torque(const Background& server) {
  for (int i = 0; i < 200 && server.out().find(": torque\n") == std::string::npos; ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(25));
  }
  ASSERT_NE(server.out().find(": torque\n"), std::string::npos) << server.out();
  std::this_thread::sleep_for(std::chrono::milliseconds(500));
}

// A short elbow exercise (a few seconds) starting at the server's default posture.
inline std::string short_exercise(const std::string& dir, int repetitions) {
  std::filesystem::create_directories(dir);
  const std::string path = dir + "/short-elbow.yaml";
  std::ofstream(path) << "name: short-elbow\ndescription: \"10° of elbow flexion, for the live tests\"\nspace: joint\n"
                         "profile: cubic\nmax_velocity_deg_s: 25\nrepetitions: "
                      << repetitions << "\ndwell_s: 0.2\nrest_deg: [30, 20, 0, 90, 0, -5, 0]\nwaypoints:\n"
                         "  - {elbow: 80}\n";
  return path;
}

inline nlohmann::json read_json(const std::string& path) { return nlohmann::json::parse(slurp(path)); }

inline const std::string kRelaxedServer = " --watchdog-ms 200";
#ifdef EXOSERVO_SANITIZED
inline const std::string kRt;  // mlockall over the sanitizer's shadow memory: not in a test
#else
inline const std::string kRt = " --rt";
#endif
inline const std::string kRelaxedRun = " --link-timeout-ms 200";

// Whether a stall of the machine explains the supervisor's stopping a CTC session, so that what
// the stop kept from being judged (the tracking, the SIGINT's path) is skipped, not failed. While
// the controller's process is stalled for T the robot applies the last torque and the reference
// moves on; the first tick after it answers the velocity error built up with about kv·T times the
// torque error the stall left, and the position error with kp·T²/2 (seed 000's elbow: kv 250 s⁻¹,
// kp 4500 s⁻², in M-space, config/controllers/ctc.yaml): on this machine loaded, stalls of 17–50
// ms made CTC command 45–48 N·m at the elbow, three times its 15 N·m (docs/results.md, "A stalled
// loop"). The bound is the system's own: a loop silent for more than the shipped watchdogs' 10 ms
// (robot-server --watchdog-ms, run --link-timeout-ms) is a broken loop, which these tests relax
// to 200 ms (kRelaxed…) so that a session survives it. So a stop is excused only if it is that one:
// a torque limit, after a tick more than 10 ms late, while the tick itself fitted its period at
// the median (the machine stalled, not the code).
inline constexpr double kShippedWatchdogMs = 10.0;
inline bool stall_excuses_the_stop(const nlohmann::json& metrics) {
  const nlohmann::json& events = metrics["safety"]["events"];
  return metrics["safety"]["stopped"].get<bool>() && !events.empty() && events[0]["kind"] == "torque_limit" &&
         metrics["live"]["tick_lateness_ms_max"].get<double>() > kShippedWatchdogMs &&
         metrics["timing"]["tick_us_p50"].get<double>() < 500.0;
}
// What a failure message needs to say about the loop's timing and the supervisor.
inline std::string timing_and_safety(const nlohmann::json& metrics) {
  return "loop lateness p99.9 " + std::to_string(metrics["live"]["tick_lateness_ms_p999"].get<double>()) +
         " ms, max " + std::to_string(metrics["live"]["tick_lateness_ms_max"].get<double>()) + " ms; stale ticks " +
         std::to_string(metrics["link"]["stale_ticks"].get<double>()) + " of " +
         std::to_string(metrics["ticks"].get<double>()) + "; tick body p99 " +
         std::to_string(metrics["timing"]["tick_us_p99"].get<double>()) + " µs; safety events " +
         metrics["safety"]["events"].dump();
}

}  // namespace exoservo::testing
