#pragma once
// Runs independent tasks 0..count-1 on up to `threads` threads (the calling thread included); the
// first exception is rethrown after all workers stopped.
#include <cstddef>
#include <functional>

namespace scoretrack::eval {

void parallel_for(std::size_t count, unsigned threads, const std::function<void(std::size_t)>& task);

// 0 = hardware concurrency.
unsigned resolve_threads(unsigned threads);

}  // namespace scoretrack::eval
