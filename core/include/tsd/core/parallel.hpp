#pragma once
// Independent work items on several threads, with results that cannot depend on how many.

#include <cstddef>
#include <functional>

namespace tsd {

/// Calls body(worker, i) once for every i in [0, count), on min(threads, count) threads (the
/// caller's among them). `worker` ∈ [0, threads) names the thread, so per-thread state can live
/// in an array indexed by it. Items are handed out in increasing order but to whichever thread
/// is free: a body must write only what belongs to its i. The first exception a body throws is
/// rethrown once every thread has stopped (the others take no new items).
/// Precondition: threads ≥ 1.
void parallel_for(std::size_t count, int threads,
                  const std::function<void(int worker, std::size_t i)>& body);

}  // namespace tsd
