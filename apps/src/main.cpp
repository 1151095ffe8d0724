// exoservo: the command line. Parses arguments, runs the chosen subcommand, maps errors to exit
// codes (2: bad input, 1: internal failure) with a one-line message on stderr.
#include <fmt/core.h>
#include <CLI/CLI.hpp>

#include <exception>
#include <string>
#include <vector>

#include "commands.hpp"
#include "exoservo/core/error.hpp"
#include "exoservo/core/version.hpp"

int main(int argc, char** argv) {
  using namespace exoservo::apps;
  CLI::App app{"exoservo: adaptive visual control of the ETS-MARSE upper-limb rehabilitation exoskeleton"};
  app.set_version_flag("--version", std::string("exoservo ") + exoservo::core::version());
  app.require_subcommand(0, 1);

  const std::vector<Command> commands{
      add_sim_command(app),      add_compare_command(app), add_exercises_command(app), add_controllers_command(app),
      add_subjects_command(app), add_detect_command(app),  add_model_command(app),     add_fk_command(app),
      add_dataset_command(app),  add_replay_command(app),
      add_calibrate_command(app), add_run_command(app),      add_robot_server_command(app),
      add_faults_command(app)};

  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    app.exit(e);
    return kExitBadInput;
  }

  try {
    for (const Command& command : commands) {
      if (command.app->parsed()) {
        return command.action();
      }
    }
    fmt::print("{}", app.help());
    return kExitBadInput;
  } catch (const exoservo::InputError& e) {
    fmt::print(stderr, "exoservo: error: {}\n", e.what());
    return kExitBadInput;
  } catch (const exoservo::ConfigError& e) {
    fmt::print(stderr, "exoservo: error: {}\n", e.what());
    return kExitBadInput;
  } catch (const exoservo::DriverError& e) {  // the robot unreachable or refused before any torque
    fmt::print(stderr, "exoservo: error: {}\n", e.what());
    return kExitBadInput;
  } catch (const exoservo::DatasetError& e) {
    fmt::print(stderr, "exoservo: error: {}\n", e.what());
    return kExitBadInput;
  } catch (const std::exception& e) {
    fmt::print(stderr, "exoservo: internal error: {}\n", e.what());
    return kExitFailure;
  }
}
