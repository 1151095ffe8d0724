#include "exoservo/session/progress_bar.hpp"

#include <unistd.h>

#include <algorithm>
#include <cstdio>

namespace exoservo::session {

ProgressBar::ProgressBar(std::string label, bool enabled)
    : label_(std::move(label)), enabled_(enabled), terminal_(isatty(STDERR_FILENO) != 0) {}

void ProgressBar::update(double fraction) {
  if (!enabled_) {
    return;
  }
  const int percent = static_cast<int>(std::clamp(fraction, 0.0, 1.0) * 100.0);
  if (terminal_) {
    if (percent == last_shown_) {
      return;
    }
    constexpr int kWidth = 30;
    const int filled = percent * kWidth / 100;
    std::fprintf(stderr, "\r%s [%s%s] %3d%%", label_.c_str(),
                 std::string(static_cast<std::size_t>(filled), '#').c_str(),
                 std::string(static_cast<std::size_t>(kWidth - filled), '.').c_str(), percent);
    std::fflush(stderr);
  } else {
    const int quarter = percent / 25;
    if (quarter <= last_shown_) {
      return;
    }
    std::fprintf(stderr, "%s %d%%\n", label_.c_str(), percent);
    last_shown_ = quarter;
    return;
  }
  last_shown_ = percent;
}

void ProgressBar::finish() {
  if (enabled_ && terminal_) {
    std::fprintf(stderr, "\n");
  }
}

}  // namespace exoservo::session
