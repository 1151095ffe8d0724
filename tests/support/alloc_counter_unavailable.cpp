// Sanitizer builds own the malloc family; the real-time tests skip there.
#include "alloc_counter.hpp"

namespace exoservo::testing {

bool allocation_counting_available() noexcept { return false; }
AllocationGuard::AllocationGuard() noexcept : start_(0) {}
AllocationGuard::~AllocationGuard() = default;
long AllocationGuard::count() const noexcept { return 0; }

}  // namespace exoservo::testing
