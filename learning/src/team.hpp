#pragma once
// The learner's helper threads: a job is cut into chunks that whoever is free takes, the caller
// among them. The caller never waits for a helper that has not started: on a loaded machine
// (another process on the other core) it simply does the chunks itself, where a fork/join team
// such as OpenMP's waits at every barrier for a descheduled thread (measured: a fast-preset
// update went from 0.9 to 17 ms on two threads with one core busy).

#include <functional>

namespace tsd::learning::kernels {

/// Calls fn(c) once for every chunk c in [0, chunks), on the calling thread and up to
/// threads − 1 helper threads, and returns when all are done. Which thread runs which chunk
/// varies, so fn must write only what belongs to its chunk. The helpers round and flush as the
/// caller does (x86 MXCSR). Called from several threads at once, all but one run alone.
/// Precondition: fn does not throw.
void run_chunks(int chunks, int threads, const std::function<void(int chunk)>& fn);

}  // namespace tsd::learning::kernels
