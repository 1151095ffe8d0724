#include "exoservo/core/number_text.hpp"

#include <charconv>
#include <cstdio>

namespace exoservo::core {

void append_number(std::string& out, double v) {
  char buf[32];  // the longest shortest form, "-2.2250738585072014e-308", is 24 characters
  const std::to_chars_result r = std::to_chars(buf, buf + sizeof buf, v);
  out.append(buf, r.ptr);
}

namespace {

void append_with_precision(std::string& out, double v, std::chars_format format, int precision) {
  char buf[64];
  const std::to_chars_result r = std::to_chars(buf, buf + sizeof buf, v, format, precision);
  if (r.ec == std::errc()) {
    out.append(buf, r.ptr);
    return;
  }
  // Longer than the buffer (a fixed-point number of more than 56 digits): printf's text, as
  // promised, from a buffer of the size it asks for.
  const bool fixed = format == std::chars_format::fixed;
  const int length = fixed ? std::snprintf(nullptr, 0, "%.*f", precision, v) : std::snprintf(nullptr, 0, "%.*g", precision, v);
  std::string text(static_cast<std::size_t>(length) + 1, '\0');
  if (fixed) {
    std::snprintf(text.data(), text.size(), "%.*f", precision, v);
  } else {
    std::snprintf(text.data(), text.size(), "%.*g", precision, v);
  }
  text.pop_back();
  out += text;
}

}  // namespace

void append_fixed(std::string& out, double v, int decimals) {
  append_with_precision(out, v, std::chars_format::fixed, decimals);
}

void append_significant(std::string& out, double v, int digits) {
  append_with_precision(out, v, std::chars_format::general, digits);
}

}  // namespace exoservo::core
