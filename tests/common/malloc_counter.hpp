#pragma once
// Counts every malloc, calloc and realloc of the test process by replacing them (glibc's
// __libc_* do the work), so tests can assert that a hot path allocates nothing. Include it in
// exactly one source file of a test executable: it defines the C allocation functions.
// Under AddressSanitizer, which owns the allocator, nothing is replaced and the count stays 0;
// tests check WBTUNE_COUNT_MALLOC and skip there.
#include <atomic>
#include <cstddef>

#if defined(__SANITIZE_ADDRESS__)
#define WBTUNE_COUNT_MALLOC 0
#else
#define WBTUNE_COUNT_MALLOC 1
#endif

namespace wbtune::testing {
inline std::atomic<long> heap_calls{0};
}  // namespace wbtune::testing

#if WBTUNE_COUNT_MALLOC
extern "C" {
void* __libc_malloc(std::size_t size);
void* __libc_calloc(std::size_t count, std::size_t size);
void* __libc_realloc(void* p, std::size_t size);
void* malloc(std::size_t size) {
  ++wbtune::testing::heap_calls;
  return __libc_malloc(size);
}
void* calloc(std::size_t count, std::size_t size) {
  ++wbtune::testing::heap_calls;
  return __libc_calloc(count, size);
}
void* realloc(void* p, std::size_t size) {
  ++wbtune::testing::heap_calls;
  return __libc_realloc(p, size);
}
}
#endif
