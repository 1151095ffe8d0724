#include "exoservo/core/number_list.hpp"

#include <cerrno>
#include <cmath>
#include <cstdlib>

#include "exoservo/core/error.hpp"

namespace exoservo::core {

std::vector<double> parse_number_list(const std::string& option, const std::string& text) {
  std::vector<double> values;
  std::size_t start = 0;
  while (true) {
    const std::size_t comma = text.find(',', start);
    const std::string item = text.substr(start, comma == std::string::npos ? std::string::npos : comma - start);
    const std::size_t first = item.find_first_not_of(" \t");
    const std::size_t last = item.find_last_not_of(" \t");
    const std::string trimmed = first == std::string::npos ? "" : item.substr(first, last - first + 1);
    const std::string position = "item " + std::to_string(values.size() + 1);
    if (trimmed.empty()) {
      throw InputError(option + ": " + position + " is empty (expected comma-separated numbers)");
    }
    errno = 0;
    char* end = nullptr;
    const double value = std::strtod(trimmed.c_str(), &end);
    if (end != trimmed.c_str() + trimmed.size() || errno == ERANGE || !std::isfinite(value)) {
      throw InputError(option + ": " + position + " '" + trimmed + "' is not a finite number");
    }
    values.push_back(value);
    if (comma == std::string::npos) {
      break;
    }
    start = comma + 1;
  }
  return values;
}

}  // namespace exoservo::core
