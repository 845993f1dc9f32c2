// Counts heap allocations of the whole process, for the benchmark's allocs/step column.
//
// Eigen allocates with std::malloc (not operator new), so counting operator new would miss the
// temporaries of the numerical core. On glibc the program replaces malloc, calloc, realloc and free
// with thin forwarders to glibc's own allocator (__libc_*), which the dynamic linker lets the
// executable interpose for every library. Elsewhere (or under a sanitizer, which has its own
// allocator) nothing is replaced and the count stays unavailable.

#include "alloc_counter.h"

#include <atomic>
#include <cstddef>

#if defined(__GLIBC__) && !defined(__SANITIZE_ADDRESS__) && !defined(__SANITIZE_THREAD__)
#define FIELDLAB_BENCH_COUNTS_ALLOCATIONS 1
#endif

namespace {
std::atomic<unsigned long long> g_allocations{0};
} // namespace

namespace fieldlab::bench {

bool allocationCountAvailable()
{
#ifdef FIELDLAB_BENCH_COUNTS_ALLOCATIONS
    return true;
#else
    return false;
#endif
}

unsigned long long allocationCount() { return g_allocations.load(std::memory_order_relaxed); }

} // namespace fieldlab::bench

#ifdef FIELDLAB_BENCH_COUNTS_ALLOCATIONS
extern "C" {
void *__libc_malloc(std::size_t size);
void *__libc_calloc(std::size_t count, std::size_t size);
void *__libc_realloc(void *pointer, std::size_t size);
void __libc_free(void *pointer);

void *malloc(std::size_t size) noexcept
{
    g_allocations.fetch_add(1, std::memory_order_relaxed);
    return __libc_malloc(size);
}

void *calloc(std::size_t count, std::size_t size) noexcept
{
    g_allocations.fetch_add(1, std::memory_order_relaxed);
    return __libc_calloc(count, size);
}

void *realloc(void *pointer, std::size_t size) noexcept
{
    g_allocations.fetch_add(1, std::memory_order_relaxed);
    return __libc_realloc(pointer, size);
}

void free(void *pointer) noexcept { __libc_free(pointer); }
}
#endif
