#pragma once
// Per-run peak heap memory inside one process, for `quadra bench`: malloc, calloc, realloc,
// free and the aligned allocators are wrapped (apps/heap_counter.cpp) to count live bytes
// (glibc's malloc_usable_size of each block) and the peak since the last reset. Every C and C++
// allocation of the process is counted (operator new, CGAL, Gmsh's C code). Under
// AddressSanitizer, which owns malloc, ASan's allocator hooks count the same blocks instead
// (requested sizes rather than usable sizes, so the figures are slightly smaller).
#include <cstddef>

namespace quadra::apps {

/// Starts counting. `main` calls it for `quadra bench` only, before anything else: the other
/// commands do not report the heap, and counting every malloc and free cost them about 3% of
/// a mesh run (one atomic counter shared by all threads). Blocks allocated before are not
/// counted (static initialisation: a few small ones). Under AddressSanitizer the hooks always
/// count.
void heap_counting_start();

/// True when allocations are being counted.
[[nodiscard]] bool heap_counting();

/// Bytes currently allocated (live blocks' usable sizes).
[[nodiscard]] std::ptrdiff_t heap_live_bytes();

/// Starts a peak measurement: the peak is set to the current live bytes.
void heap_reset_peak();

/// Largest heap_live_bytes() since the last heap_reset_peak().
[[nodiscard]] std::ptrdiff_t heap_peak_bytes();

}  // namespace quadra::apps
