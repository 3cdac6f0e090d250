// The replaceable global operator new and delete ([replacement.functions]), counting calls
// while a test asks. A translation unit of their own: inlined into a caller, GCC takes the
// free of a pointer from operator new for a mismatched pair (-Wmismatched-new-delete). The
// array and aligned forms' defaults forward to these or stay the library's.
#include "alloc_count.h"

#include <atomic>
#include <cstdlib>
#include <new>

namespace {
std::atomic<bool> gCounting{false};
std::atomic<uint64_t> gAllocations{0};
}  // namespace

void* operator new(std::size_t n) {
  if (gCounting.load(std::memory_order_relaxed)) gAllocations.fetch_add(1, std::memory_order_relaxed);
  if (void* p = std::malloc(n ? n : 1)) return p;
  throw std::bad_alloc();
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }

namespace meshtext::test {

void countAllocations(bool on) { gCounting = on; }
void resetAllocationCount() { gAllocations = 0; }
uint64_t allocationCount() { return gAllocations.load(); }

}  // namespace meshtext::test
