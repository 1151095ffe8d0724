#include "exoservo/core/error.hpp"

#include <utility>

namespace exoservo {
namespace {

std::string format_config_message(const std::string& file, int line, const std::string& key, const std::string& value,
                                  const std::string& problem) {
  std::string message = file;
  if (line > 0) {
    message += ":" + std::to_string(line);
  }
  message += ": ";
  if (!key.empty()) {
    message += key + ": ";
  }
  message += problem;
  if (!value.empty()) {
    message += " (value: " + value + ")";
  }
  return message;
}

}  // namespace

ConfigError::ConfigError(std::string file, int line, std::string key, std::string value, const std::string& problem)
    : Error(format_config_message(file, line, key, value, problem)),
      file_(std::move(file)),
      line_(line),
      key_(std::move(key)),
      value_(std::move(value)) {}

}  // namespace exoservo
