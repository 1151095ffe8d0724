// Doubles as text in the files exoservo writes for a program to read back (datasets, replay logs).
#pragma once

#include <string>

namespace exoservo::core {

/// Appends the shortest decimal text that reads back as exactly `v` (std::to_chars, no locale):
/// as exact as %.17g, shorter, and a third of snprintf's time.
void append_number(std::string& out, double v);

/// Appends what printf's "%.*f" (`decimals`) and "%.*g" (`digits`) print, by std::to_chars in the
/// "C" locale: the same text at a fraction of glibc's cost (its exact path for long numbers was
/// most of a replay's report), for the human-read columns beside the exact ones.
void append_fixed(std::string& out, double v, int decimals);
void append_significant(std::string& out, double v, int digits);

}  // namespace exoservo::core
