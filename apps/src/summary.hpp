// What `sim` and `compare` print, and where a run goes when --out is not given.
#pragma once

#include <string>

#include "exoservo/sim/simulated_run.hpp"

namespace exoservo::apps {

/// runs/<YYYYmmdd-HHMMSS>[-N]: a folder name that does not exist yet.
std::string fresh_run_dir(const std::string& parent);

/// The summary table printed at the end of a simulated run.
std::string summary_table(const sim::SimulationOutcome& outcome);

}  // namespace exoservo::apps
