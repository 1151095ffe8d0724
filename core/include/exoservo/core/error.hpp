// The error hierarchy. Everything that can fail fails at construction or configure time with one
// of these; messages name the file, line or field and the offending value (DESIGN.md, Errors).
#pragma once

#include <stdexcept>
#include <string>

namespace exoservo {

/// Root of every exception exoservo throws on purpose.
class Error : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// A configuration file (robot, subject, exercise, gains, ...) is unreadable or invalid.
/// what() reads "FILE:LINE: KEY: problem (value: VALUE)".
class ConfigError : public Error {
 public:
  ConfigError(std::string file, int line, std::string key, std::string value, const std::string& problem);
  const std::string& file() const noexcept { return file_; }
  int line() const noexcept { return line_; }  ///< 1-based; 0 when not known
  const std::string& key() const noexcept { return key_; }
  const std::string& value() const noexcept { return value_; }

 private:
  std::string file_;
  int line_;
  std::string key_;
  std::string value_;
};

/// Bad input on the command line or in data handed to a function (wrong count, out of range).
class InputError : public Error {
 public:
  using Error::Error;
};

/// A recorded dataset is truncated, corrupt or of the wrong format.
class DatasetError : public Error {
 public:
  using Error::Error;
};

/// A calibration could not be computed or is not trustworthy.
class CalibrationError : public Error {
 public:
  using Error::Error;
};

/// The robot driver failed or reported a fault.
class DriverError : public Error {
 public:
  using Error::Error;
};

}  // namespace exoservo
