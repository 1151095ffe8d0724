// A progress bar on stderr: redrawn in place on a terminal, a line per quarter otherwise.
#pragma once

#include <string>

namespace exoservo::session {

class ProgressBar {
 public:
  explicit ProgressBar(std::string label, bool enabled = true);
  void update(double fraction);
  void finish();

 private:
  std::string label_;
  bool enabled_;
  bool terminal_;
  int last_shown_ = -1;
};

}  // namespace exoservo::session
