#pragma once
/// @file alloc_counter.hpp
/// Counts heap allocations made by the calling thread, to prove that a
/// real-time path allocates nothing.
///
/// The counter replaces the global operator new/delete family and interposes
/// malloc/calloc/realloc/aligned_alloc/posix_memalign (forwarding to glibc's
/// __libc_* functions), so it sees C++ `new`, Eigen's aligned_malloc and any C
/// library allocation alike. Under ASan/TSan the sanitizer owns malloc, so the
/// counter is unavailable there (available() returns false) and tests that
/// depend on it skip with a message.

#include <cstdint>

namespace ganglion::test {

/// True when allocation counting is compiled in (not a sanitizer build).
bool allocation_counting_available();

/// Number of allocations made by this thread while a guard was active.
std::uint64_t thread_allocations();

/// While alive, counts every allocation this thread makes.
/// Usage: `AllocationGuard g; hot_path(); CHECK(g.count() == 0);`
class AllocationGuard {
 public:
  AllocationGuard();
  ~AllocationGuard();
  AllocationGuard(const AllocationGuard&) = delete;
  AllocationGuard& operator=(const AllocationGuard&) = delete;

  /// Allocations by this thread since the guard was made.
  std::uint64_t count() const;

 private:
  std::uint64_t start_;
};

}  // namespace ganglion::test
