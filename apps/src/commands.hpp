// Registration of the exoservo subcommands; each lives in command_<name>.cpp.
#pragma once

#include <cstdint>
#include <functional>
#include <string>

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
Command add_dataset_command(CLI::App& app);
Command add_replay_command(CLI::App& app);
Command add_calibrate_command(CLI::App& app);
Command add_run_command(CLI::App& app);
Command add_faults_command(CLI::App& app);
Command add_robot_server_command(CLI::App& app);

/// Adds `--seed N` to `sub`: a whole number 0 … 2⁶⁴ − 1; anything else (a sign, a fraction,
/// trailing text) is refused with a message that quotes it, rather than wrapped around.
void add_seed_option(CLI::App& sub, std::uint64_t& seed, const std::string& description);

/// Process exit codes.
inline constexpr int kExitOk = 0;
inline constexpr int kExitFailure = 1;   ///< something went wrong inside exoservo
inline constexpr int kExitBadInput = 2;  ///< bad arguments or input files

}  // namespace exoservo::apps
