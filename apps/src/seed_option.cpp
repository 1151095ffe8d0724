// --seed: a whole number 0 … 2⁶⁴ − 1, for every command that draws a plant (commands.hpp).
#include <CLI/CLI.hpp>

#include <cerrno>
#include <cstdlib>

#include "commands.hpp"

namespace exoservo::apps {

void add_seed_option(CLI::App& sub, std::uint64_t& seed, const std::string& description) {
  const CLI::Validator whole_number(
      [](const std::string& text) -> std::string {
        const bool digits = !text.empty() && text.find_first_not_of("0123456789") == std::string::npos;
        errno = 0;
        if (digits) {
          std::strtoull(text.c_str(), nullptr, 10);
        }
        return digits && errno == 0 ? std::string() : "'" + text + "' is not a whole number from 0 to 2^64 - 1";
      },
      "UINT");
  sub.add_option("--seed", seed, description)->check(whole_number)->capture_default_str();
}

}  // namespace exoservo::apps
