#pragma once
// Process-wide count of heap allocations (malloc, calloc, realloc, and so operator new).

namespace fieldlab::bench {

/// Whether allocationCount() counts (glibc, no sanitizer); otherwise it always returns 0.
bool allocationCountAvailable();

/// Allocations made by the process so far.
unsigned long long allocationCount();

} // namespace fieldlab::bench
