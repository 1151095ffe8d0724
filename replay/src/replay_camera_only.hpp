// The replay of a camera-only dataset (`exoservo dataset import`): the tracker alone over its
// images (datasets/README.md, "Replaying it").
#pragma once

#include <string>

#include "replay_files.hpp"
#include "exoservo/replay/replay_session.hpp"

namespace exoservo::replay {

/// Tracks every image, writes metrics.json, log.csv (a pose per image) and report.html into
/// request.out_dir once done, and returns the summary to print.
ReplayOutcome replay_camera_only(const ReplayRequest& request, const datasets::ExtractedFiles& files);

}  // namespace exoservo::replay
