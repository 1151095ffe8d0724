// exoservo faults: the fault matrix (docs/safety.md).
#include <fmt/core.h>
#include <CLI/CLI.hpp>

#include <algorithm>
#include <memory>

#include "commands.hpp"
#include "exoservo/robotsim/fault_matrix.hpp"
#include "summary.hpp"

namespace exoservo::apps {

Command add_faults_command(CLI::App& app) {
  CLI::App* sub = app.add_subcommand(
      "faults", "Run every fault case in virtual time through the driver protocol and the supervisor (docs/safety.md)");
  auto request = std::make_shared<robotsim::FaultRequest>();
  auto list = std::make_shared<bool>(false);
  auto quiet = std::make_shared<bool>(false);
  sub->add_option("--out", request->out_dir, "Output folder, new or empty (default: runs/<timestamp>)");
  sub->add_option("--cases", request->only, "Only these cases, comma-separated (default: all)");
  sub->add_flag("--list", *list, "List the cases and exit");
  sub->add_flag("--quiet", *quiet, "No progress");
  return {sub, [request, list, quiet]() {
            if (*list) {
              for (const std::string& name : robotsim::fault_case_names()) fmt::print("{}\n", name);
              return kExitOk;
            }
            robotsim::FaultRequest r = *request;
            if (r.out_dir.empty()) r.out_dir = fresh_run_dir("runs");
            r.show_progress = !*quiet;
            const std::vector<robotsim::FaultRow> rows = robotsim::run_fault_matrix(r);
            fmt::print("{}→ {}/faults.md\n", robotsim::fault_table(rows), r.out_dir);
            const bool all_safe = std::all_of(rows.begin(), rows.end(), [](const robotsim::FaultRow& row) { return row.safe; });
            return all_safe ? kExitOk : kExitFailure;
          }};
}

}  // namespace exoservo::apps
