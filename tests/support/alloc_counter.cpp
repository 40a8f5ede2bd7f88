// Allocation counter: see alloc_counter.hpp for the contract.
//
// Counting is per thread (thread_local depth and count), so a drain thread or
// a doctest reporter allocating elsewhere does not disturb a guarded section.
#include "support/alloc_counter.hpp"

#include <cstddef>
#include <cstdlib>
#include <new>

namespace {

thread_local int t_guard_depth = 0;            // > 0 while an AllocationGuard is alive
thread_local std::uint64_t t_allocations = 0;  // allocations seen while guarded

inline void note_allocation() {
  if (t_guard_depth > 0) ++t_allocations;
}

}  // namespace

namespace ganglion::test {

#if defined(GANGLION_SANITIZER_BUILD)
bool allocation_counting_available() {
  return false;
}
#else
bool allocation_counting_available() {
  return true;
}
#endif

std::uint64_t thread_allocations() {
  return t_allocations;
}

AllocationGuard::AllocationGuard() : start_(t_allocations) {
  ++t_guard_depth;
}
AllocationGuard::~AllocationGuard() {
  --t_guard_depth;
}
std::uint64_t AllocationGuard::count() const {
  return t_allocations - start_;
}

}  // namespace ganglion::test

#if !defined(GANGLION_SANITIZER_BUILD)

// ---- C allocation functions: count, then forward to glibc ----------------
extern "C" {
void* __libc_malloc(std::size_t);
void* __libc_calloc(std::size_t, std::size_t);
void* __libc_realloc(void*, std::size_t);
void* __libc_memalign(std::size_t, std::size_t);
void __libc_free(void*);

void* malloc(std::size_t size) {
  note_allocation();
  return __libc_malloc(size);
}
void* calloc(std::size_t n, std::size_t size) {
  note_allocation();
  return __libc_calloc(n, size);
}
void* realloc(void* p, std::size_t size) {
  note_allocation();
  return __libc_realloc(p, size);
}
void* aligned_alloc(std::size_t alignment, std::size_t size) {
  note_allocation();
  return __libc_memalign(alignment, size);
}
int posix_memalign(void** out, std::size_t alignment, std::size_t size) {
  note_allocation();
  void* p = __libc_memalign(alignment, size);
  if (p == nullptr) return 12;  // ENOMEM
  *out = p;
  return 0;
}
void free(void* p) {
  __libc_free(p);
}
}

// ---- C++ allocation functions: all routed through the counted malloc -----
namespace {
void* counted_new(std::size_t size) {
  void* p = std::malloc(size == 0 ? 1 : size);
  if (p == nullptr) throw std::bad_alloc();
  return p;
}
void* counted_new_aligned(std::size_t size, std::align_val_t al) {
  void* p = nullptr;
  if (posix_memalign(&p, static_cast<std::size_t>(al), size == 0 ? 1 : size) != 0) {
    throw std::bad_alloc();
  }
  return p;
}
}  // namespace

void* operator new(std::size_t size) {
  return counted_new(size);
}
void* operator new[](std::size_t size) {
  return counted_new(size);
}
void* operator new(std::size_t size, const std::nothrow_t&) noexcept {
  return std::malloc(size == 0 ? 1 : size);
}
void* operator new[](std::size_t size, const std::nothrow_t&) noexcept {
  return std::malloc(size == 0 ? 1 : size);
}
void* operator new(std::size_t size, std::align_val_t al) {
  return counted_new_aligned(size, al);
}
void* operator new[](std::size_t size, std::align_val_t al) {
  return counted_new_aligned(size, al);
}
void operator delete(void* p) noexcept {
  std::free(p);
}
void operator delete[](void* p) noexcept {
  std::free(p);
}
void operator delete(void* p, std::size_t) noexcept {
  std::free(p);
}
void operator delete[](void* p, std::size_t) noexcept {
  std::free(p);
}
void operator delete(void* p, std::align_val_t) noexcept {
  std::free(p);
}
void operator delete[](void* p, std::align_val_t) noexcept {
  std::free(p);
}
void operator delete(void* p, std::size_t, std::align_val_t) noexcept {
  std::free(p);
}
void operator delete[](void* p, std::size_t, std::align_val_t) noexcept {
  std::free(p);
}

#endif  // !GANGLION_SANITIZER_BUILD
