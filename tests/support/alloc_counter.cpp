// Interposes the malloc family for the whole test process. glibc exports its implementation as
// __libc_malloc & co., which we forward to; every allocation while counting is enabled on this
// thread increments the counter. (Eigen's EIGEN_RUNTIME_NO_MALLOC would only see Eigen's own
// allocations; this catches std::vector, std::string and anything else too.)
#include "alloc_counter.hpp"

#include <cstddef>

extern "C" {
void* __libc_malloc(std::size_t size);
void* __libc_calloc(std::size_t n, std::size_t size);
void* __libc_realloc(void* p, std::size_t size);
void* __libc_memalign(std::size_t alignment, std::size_t size);
void __libc_free(void* p);
}

namespace {
thread_local long allocations = 0;
thread_local int depth = 0;
inline void note() noexcept {
  if (depth > 0) {
    ++allocations;
  }
}
}  // namespace

extern "C" {
void* malloc(std::size_t size) {
  note();
  return __libc_malloc(size);
}
void* calloc(std::size_t n, std::size_t size) {
  note();
  return __libc_calloc(n, size);
}
void* realloc(void* p, std::size_t size) {
  note();
  return __libc_realloc(p, size);
}
void* memalign(std::size_t alignment, std::size_t size) {
  note();
  return __libc_memalign(alignment, size);
}
void* aligned_alloc(std::size_t alignment, std::size_t size) {
  note();
  return __libc_memalign(alignment, size);
}
int posix_memalign(void** out, std::size_t alignment, std::size_t size) {
  note();
  void* p = __libc_memalign(alignment, size);
  if (p == nullptr) {
    return 12;  // ENOMEM
  }
  *out = p;
  return 0;
}
void free(void* p) { __libc_free(p); }
}

namespace exoservo::testing {

bool allocation_counting_available() noexcept { return true; }

AllocationGuard::AllocationGuard() noexcept : start_(allocations) { ++depth; }
AllocationGuard::~AllocationGuard() { --depth; }
long AllocationGuard::count() const noexcept { return allocations - start_; }

}  // namespace exoservo::testing
