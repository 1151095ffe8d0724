// What `sim`, `compare`, `run` and `replay` print, and where a run goes when --out is not given.
#pragma once

#include <string>

#include "exoservo/live/live_session.hpp"
#include "exoservo/replay/replay_session.hpp"
#include "exoservo/sim/simulated_run.hpp"

namespace exoservo::apps {

/// runs/<YYYYmmdd-HHMMSS>[-N]: a folder name that does not exist yet.
std::string fresh_run_dir(const std::string& parent);

/// The summary table printed at the end of a simulated run.
std::string summary_table(const sim::SimulationOutcome& outcome);

/// What `run` prints at the end: the errors against the encoders, the camera, the lateness, the
/// link.
std::string live_summary(const live::LiveRequest& request, const live::LiveOutcome& outcome);

/// What `replay` prints at the end, from its metrics.json: how the replay compares with the
/// recording (or, camera only, what the tracker found).
std::string replay_summary(const replay::ReplayRequest& request, const replay::ReplayOutcome& outcome);

}  // namespace exoservo::apps
