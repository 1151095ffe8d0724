#include "realtime_setup.hpp"

#include <pthread.h>
#include <sched.h>
#include <sys/mman.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

namespace exoservo::live {

std::vector<std::string> make_thread_realtime(int priority) {
  std::vector<std::string> warnings;
  if (mlockall(MCL_CURRENT | MCL_FUTURE) != 0) {
    warnings.push_back(std::string("--rt: mlockall refused (") + std::strerror(errno) +
                       "): memory may page out under pressure");
  }
  sched_param param{};
  param.sched_priority = priority;
  if (const int err = pthread_setschedparam(pthread_self(), SCHED_FIFO, &param); err != 0) {
    warnings.push_back(std::string("--rt: SCHED_FIFO refused (") + std::strerror(err) +
                       "): the control thread runs at normal priority (run as root or grant CAP_SYS_NICE / "
                       "an rtprio limit)");
  }
  const long cpus = sysconf(_SC_NPROCESSORS_ONLN);
  if (cpus > 1) {
    cpu_set_t set;
    CPU_ZERO(&set);
    CPU_SET(static_cast<int>(cpus - 1), &set);
    if (const int err = pthread_setaffinity_np(pthread_self(), sizeof set, &set); err != 0) {
      warnings.push_back(std::string("--rt: CPU affinity refused (") + std::strerror(err) + ")");
    }
  } else {
    warnings.push_back("--rt: one CPU only: the control thread shares it with everything else");
  }
  return warnings;
}

}  // namespace exoservo::live
