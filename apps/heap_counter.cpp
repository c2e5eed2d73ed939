// Counting live heap bytes. Normally the malloc family is wrapped (glibc's documented malloc
// replacement: the replacements call glibc's own __libc_* allocator). Under AddressSanitizer,
// which owns malloc, the sanitizer's allocator hooks count instead: a malloc hook with each
// block's size and a free hook that asks the allocator for the size of the block being freed.
#include "apps/heap_counter.hpp"

#include <atomic>
#include <cerrno>
#include <cstddef>

#if defined(__SANITIZE_ADDRESS__)
#define QUADRA_HEAP_ASAN 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define QUADRA_HEAP_ASAN 1
#endif
#endif
#ifndef QUADRA_HEAP_ASAN
#define QUADRA_HEAP_ASAN 0
#endif

#if QUADRA_HEAP_ASAN
#if __has_include(<sanitizer/allocator_interface.h>)
#include <sanitizer/allocator_interface.h>
#else
// GCC 12 ships the sanitizer runtime (libasan) with these entry points but not the header.
extern "C" {
int __sanitizer_install_malloc_and_free_hooks(void (*malloc_hook)(const volatile void*,
                                                                  std::size_t),
                                              void (*free_hook)(const volatile void*));
int __sanitizer_get_ownership(const volatile void* p);
std::size_t __sanitizer_get_allocated_size(const volatile void* p);
std::size_t __sanitizer_get_current_allocated_bytes();
}
#endif
#else
#include <malloc.h>

extern "C" {
void* __libc_malloc(std::size_t);
void* __libc_calloc(std::size_t, std::size_t);
void* __libc_realloc(void*, std::size_t);
void __libc_free(void*);
void* __libc_memalign(std::size_t, std::size_t);
}
#endif

namespace quadra::apps {
namespace {

std::atomic<std::ptrdiff_t> g_live{0};
std::atomic<std::ptrdiff_t> g_peak{0};
/// Whether the malloc wrappers count (heap_counting_start); set in main before any thread.
std::atomic<bool> g_on{false};

}  // namespace

void count_heap(std::ptrdiff_t delta) noexcept;

void count_heap(std::ptrdiff_t delta) noexcept {
  const std::ptrdiff_t now = g_live.fetch_add(delta, std::memory_order_relaxed) + delta;
  if (delta <= 0) return;
  std::ptrdiff_t peak = g_peak.load(std::memory_order_relaxed);
  while (now > peak && !g_peak.compare_exchange_weak(peak, now, std::memory_order_relaxed)) {
  }
}

void heap_counting_start() { g_on.store(true, std::memory_order_relaxed); }

#if QUADRA_HEAP_ASAN
namespace {

void asan_malloc_hook(const volatile void* /*p*/, std::size_t n) {
  count_heap(static_cast<std::ptrdiff_t>(n));
}

void asan_free_hook(const volatile void* p) {
  // Called before the block is released, so its size is still known; a block the allocator
  // does not own is ASan's own report to make, not ours.
  if (p != nullptr && __sanitizer_get_ownership(p)) {
    count_heap(-static_cast<std::ptrdiff_t>(__sanitizer_get_allocated_size(p)));
  }
}

/// Installed during static initialisation, before main starts a thread (the hooks' contract).
/// The blocks allocated before are taken from ASan's own total, so later frees of them do not
/// drive the count below zero.
const bool g_hooks_installed = [] {
  count_heap(static_cast<std::ptrdiff_t>(__sanitizer_get_current_allocated_bytes()));
  return __sanitizer_install_malloc_and_free_hooks(asan_malloc_hook, asan_free_hook) != 0;
}();

}  // namespace

bool heap_counting() { return g_hooks_installed; }
#else
bool heap_counting() { return g_on.load(std::memory_order_relaxed); }
#endif
std::ptrdiff_t heap_live_bytes() { return g_live.load(std::memory_order_relaxed); }
void heap_reset_peak() { g_peak.store(g_live.load(std::memory_order_relaxed)); }
std::ptrdiff_t heap_peak_bytes() { return g_peak.load(std::memory_order_relaxed); }

}  // namespace quadra::apps

#if !QUADRA_HEAP_ASAN
namespace {

std::ptrdiff_t usable(void* p) noexcept {
  return p ? static_cast<std::ptrdiff_t>(malloc_usable_size(p)) : 0;
}

bool on() noexcept { return quadra::apps::g_on.load(std::memory_order_relaxed); }

}  // namespace

extern "C" {

void* malloc(std::size_t n) {
  void* p = __libc_malloc(n);
  if (on()) quadra::apps::count_heap(usable(p));
  return p;
}

void* calloc(std::size_t n, std::size_t m) {
  void* p = __libc_calloc(n, m);
  if (on()) quadra::apps::count_heap(usable(p));
  return p;
}

void* realloc(void* old, std::size_t n) {
  if (!on()) return __libc_realloc(old, n);
  const std::ptrdiff_t before = usable(old);
  void* p = __libc_realloc(old, n);
  if (p != nullptr || n == 0) quadra::apps::count_heap(usable(p) - before);
  return p;
}

void free(void* p) {
  if (on()) quadra::apps::count_heap(-usable(p));
  __libc_free(p);
}

void* memalign(std::size_t align, std::size_t n) {
  void* p = __libc_memalign(align, n);
  if (on()) quadra::apps::count_heap(usable(p));
  return p;
}

void* aligned_alloc(std::size_t align, std::size_t n) { return memalign(align, n); }

int posix_memalign(void** out, std::size_t align, std::size_t n) {
  if (align < sizeof(void*) || (align & (align - 1)) != 0) return EINVAL;
  void* p = memalign(align, n);
  if (p == nullptr) return ENOMEM;
  *out = p;
  return 0;
}

void* valloc(std::size_t n) { return memalign(4096, n); }

void* pvalloc(std::size_t n) { return memalign(4096, (n + 4095) / 4096 * 4096); }

}  // extern "C"
#endif
