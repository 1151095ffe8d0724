// Counts heap allocations made by the current thread while a guard is alive. The counting
// malloc family lives in alloc_counter.cpp and is linked only into the real-time test binary.
#pragma once

namespace exoservo::testing {

/// False when the binary was built without the counting allocator (sanitizer builds).
bool allocation_counting_available() noexcept;

class AllocationGuard {
 public:
  AllocationGuard() noexcept;
  ~AllocationGuard();
  AllocationGuard(const AllocationGuard&) = delete;
  AllocationGuard& operator=(const AllocationGuard&) = delete;
  /// Allocations (malloc, calloc, realloc, aligned variants, hence every operator new) so far.
  long count() const noexcept;

 private:
  long start_;
};

}  // namespace exoservo::testing
