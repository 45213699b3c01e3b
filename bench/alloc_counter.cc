// Replacement global operator new/delete (every form). While a HeapMeasurement is alive they
// keep a running byte count, taken from malloc_usable_size at both ends so they always agree.
#include "bench/alloc_counter.h"

#include <malloc.h>

#include <atomic>
#include <cstdlib>
#include <new>

namespace cautery::bench {

namespace {

std::atomic<bool> g_on{false};
std::atomic<std::int64_t> g_live{0};
std::atomic<std::int64_t> g_peak{0};
std::atomic<std::int64_t> g_count{0};

void* note_alloc(void* p) {
    if (p == nullptr || !g_on.load(std::memory_order_relaxed)) return p;
    const auto n = static_cast<std::int64_t>(malloc_usable_size(p));
    const std::int64_t now = g_live.fetch_add(n, std::memory_order_relaxed) + n;
    g_count.fetch_add(1, std::memory_order_relaxed);
    std::int64_t peak = g_peak.load(std::memory_order_relaxed);
    while (now > peak && !g_peak.compare_exchange_weak(peak, now, std::memory_order_relaxed)) {
    }
    return p;
}

void* allocate(std::size_t n) {
    void* p = std::malloc(n == 0 ? 1 : n);
    if (p == nullptr) throw std::bad_alloc();
    return note_alloc(p);
}

void* allocate_aligned(std::size_t n, std::align_val_t al) {
    void* p = nullptr;
    const auto a = static_cast<std::size_t>(al);
    if (posix_memalign(&p, a < sizeof(void*) ? sizeof(void*) : a, n == 0 ? 1 : n) != 0)
        throw std::bad_alloc();
    return note_alloc(p);
}

void* allocate_nothrow(std::size_t n) noexcept {
    void* p = std::malloc(n == 0 ? 1 : n);
    return note_alloc(p);
}

void* allocate_aligned_nothrow(std::size_t n, std::align_val_t al) noexcept {
    try {
        return allocate_aligned(n, al);
    } catch (...) {
        return nullptr;
    }
}

void note_free(void* p) noexcept {
    if (p == nullptr) return;
    if (g_on.load(std::memory_order_relaxed))
        g_live.fetch_sub(static_cast<std::int64_t>(malloc_usable_size(p)),
                         std::memory_order_relaxed);
    std::free(p);
}

}  // namespace

HeapMeasurement::HeapMeasurement() {
    g_live.store(0);
    g_peak.store(0);
    g_count.store(0);
    g_on.store(true);
}
HeapMeasurement::~HeapMeasurement() { g_on.store(false); }
std::int64_t HeapMeasurement::live_bytes() const { return g_live.load(); }
std::int64_t HeapMeasurement::peak_bytes() const { return g_peak.load(); }
std::int64_t HeapMeasurement::allocations() const { return g_count.load(); }

}  // namespace cautery::bench

namespace cb = cautery::bench;

void* operator new(std::size_t n) { return cb::allocate(n); }
void* operator new[](std::size_t n) { return cb::allocate(n); }
void* operator new(std::size_t n, const std::nothrow_t&) noexcept {
    return cb::allocate_nothrow(n);
}
void* operator new[](std::size_t n, const std::nothrow_t&) noexcept {
    return cb::allocate_nothrow(n);
}
void* operator new(std::size_t n, std::align_val_t a) { return cb::allocate_aligned(n, a); }
void* operator new[](std::size_t n, std::align_val_t a) { return cb::allocate_aligned(n, a); }
void* operator new(std::size_t n, std::align_val_t a, const std::nothrow_t&) noexcept {
    return cb::allocate_aligned_nothrow(n, a);
}
void* operator new[](std::size_t n, std::align_val_t a, const std::nothrow_t&) noexcept {
    return cb::allocate_aligned_nothrow(n, a);
}

void operator delete(void* p) noexcept { cb::note_free(p); }
void operator delete[](void* p) noexcept { cb::note_free(p); }
void operator delete(void* p, std::size_t) noexcept { cb::note_free(p); }
void operator delete[](void* p, std::size_t) noexcept { cb::note_free(p); }
void operator delete(void* p, const std::nothrow_t&) noexcept { cb::note_free(p); }
void operator delete[](void* p, const std::nothrow_t&) noexcept { cb::note_free(p); }
void operator delete(void* p, std::align_val_t) noexcept { cb::note_free(p); }
void operator delete[](void* p, std::align_val_t) noexcept { cb::note_free(p); }
void operator delete(void* p, std::size_t, std::align_val_t) noexcept { cb::note_free(p); }
void operator delete[](void* p, std::size_t, std::align_val_t) noexcept { cb::note_free(p); }
void operator delete(void* p, std::align_val_t, const std::nothrow_t&) noexcept {
    cb::note_free(p);
}
void operator delete[](void* p, std::align_val_t, const std::nothrow_t&) noexcept {
    cb::note_free(p);
}
