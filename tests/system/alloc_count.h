// Counting the allocations of a test process (docs/CONTRIBUTING.md §7: a warm frame allocates
// nothing). Linking alloc_count.cpp replaces the global operator new of the whole executable.
#pragma once

#include <cstdint>

namespace meshtext::test {

// Counting on or off; the count of operator new calls while it was on since the last reset.
void countAllocations(bool on);
void resetAllocationCount();
uint64_t allocationCount();

}  // namespace meshtext::test
