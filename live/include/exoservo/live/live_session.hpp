// `exoservo run`: a live session against a robot over the driver protocol (docs/protocol.md) on
// the wall clock. The same tick, supervisor and loop as `sim`; a RobotClient as the driver, a
// LivePacer on absolute 2 kHz deadlines, the loop on its own thread, the camera's capture and
// tracker threads feeding its mailbox (live_camera.hpp), and a status line on the main one. Writes metrics.json, log.csv and report.html as `sim` does (scored against the
// encoders: a live run has no truth), and with --record the session as a dataset.
#pragma once

#include <cstdint>
#include <string>

#include "exoservo/report/metrics.hpp"
#include "exoservo/robotlink/robot_client.hpp"

namespace exoservo::live {

struct LiveRequest {
  std::string robot_url;  ///< udp://HOST:PORT
  std::string exercise;
  std::string controller;
  std::string subject;
  std::string robot = "ets-marse";
  std::string config;       ///< session file; empty: the shipped sim/default.yaml (loop, nominal, supervisor)
  std::string calibration;  ///< a calibration file: its corrections applied to the nominal model
  /// The camera (vision::open_frame_source: http://…, rtsp://…, v4l2:/dev/videoN, kinect, a video
  /// file, a folder of images); needed for Cartesian exercises, optional (measured and recorded)
  /// for joint ones.
  std::string camera;
  std::string intrinsics;         ///< the tracker's lens; empty: the calibration's, else the session file's
  double camera_latency_ms = 0.0; ///< the source's capture-to-delivery delay (live_camera.hpp)
  std::string record_dir;
  std::string out_dir;
  bool realtime = false;         ///< --rt
  double connect_timeout = 3.0;  ///< s to wait for the robot's first state
  double state_timeout = 0.010;  ///< s without a new state before the link counts as lost
  bool show_status = true;
};

struct LiveOutcome {
  std::string metrics_json;  ///< metrics.json as written (its `live` and `link` sections included)
  report::RunInfo info;
  report::Metrics metrics;
  robotlink::ClientCounters link;  ///< the link's counts
  std::uint64_t overruns = 0;      ///< ticks whose body and recording ended after the next deadline
  bool link_lost = false;  ///< the robot stopped answering: the session ended without its stop sequence
  bool robot_braked = false;  ///< the robot's watchdog braked it (it heard no command in time)
};

/// Checks every file and the robot before any torque is sent (InputError / ConfigError /
/// DriverError: exit 2), runs the session, writes the files.
LiveOutcome run_live(const LiveRequest& request);

}  // namespace exoservo::live
