// Doubles as text in the files exoservo writes for a program to read back (datasets, replay logs).
#pragma once

#include <string>

namespace exoservo::core {

/// Appends the shortest decimal text that reads back as exactly `v` (std::to_chars, no locale):
/// as exact as %.17g, shorter, and a third of snprintf's time.
void append_number(std::string& out, double v);

}  // namespace exoservo::core
