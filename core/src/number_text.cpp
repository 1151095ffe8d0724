#include "exoservo/core/number_text.hpp"

#include <charconv>

namespace exoservo::core {

void append_number(std::string& out, double v) {
  char buf[32];  // the longest shortest form, "-2.2250738585072014e-308", is 24 characters
  const std::to_chars_result r = std::to_chars(buf, buf + sizeof buf, v);
  out.append(buf, r.ptr);
}

}  // namespace exoservo::core
