// Registration of the exoservo subcommands; each lives in command_<name>.cpp.
#pragma once

#include <functional>

namespace CLI {
class App;
}

namespace exoservo::apps {

/// A subcommand's work, run after parsing; returns the process exit code.
using CommandAction = std::function<int()>;

/// A registered subcommand and what to run when it is chosen.
struct Command {
  CLI::App* app = nullptr;
  CommandAction action;
};

Command add_model_command(CLI::App& app);
Command add_fk_command(CLI::App& app);
Command add_sim_command(CLI::App& app);
Command add_detect_command(CLI::App& app);
Command add_compare_command(CLI::App& app);
Command add_exercises_command(CLI::App& app);
Command add_controllers_command(CLI::App& app);
Command add_subjects_command(CLI::App& app);

/// Process exit codes.
inline constexpr int kExitOk = 0;
inline constexpr int kExitFailure = 1;   ///< something went wrong inside exoservo
inline constexpr int kExitBadInput = 2;  ///< bad arguments or input files

}  // namespace exoservo::apps
