// resolve_threads (LoopPool is header-only: its run() is inlined into the loops it serves).
#include "mesh/loop_pool.hpp"

#include <algorithm>

namespace quadra::mesh {

int resolve_threads(int threads) {
  if (threads > 0) return threads;
  return int(std::max(1u, std::thread::hardware_concurrency()));
}

}  // namespace quadra::mesh
