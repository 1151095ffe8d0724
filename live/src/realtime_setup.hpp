// `run --rt`: what a real-time control thread asks of the OS. Each step that the OS refuses
// (no privilege, no real-time kernel, one CPU) is a warning, not a failure: the run goes on at
// normal priority and says so.
#pragma once

#include <string>
#include <vector>

namespace exoservo::live {

/// For the calling thread: SCHED_FIFO at `priority`, pinned to the last CPU; for the process:
/// mlockall (no page faults in the loop). Returns a warning per step refused.
std::vector<std::string> make_thread_realtime(int priority = 80);

}  // namespace exoservo::live
