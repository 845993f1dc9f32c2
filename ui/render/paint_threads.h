#pragma once
// The renderer's helper threads: work that a paint splits into independent parts (a curve per run,
// a band of the image) runs on the calling thread and on threads of its own, never on a pool that
// solves (the compute engine's jobs would make a paint wait behind them).

#include <functional>

namespace fieldlab {

/// Runs job(i) for every i in [0, count) and returns when all have run: on the calling thread and
/// on up to (cores − 1) helper threads, which take the next i as they free up. The jobs may run in
/// any order and must not write to shared state; what a job makes must not depend on the thread
/// that makes it. The first exception a job throws is rethrown here once all have run. A job must
/// not call runInParallel itself.
void runInParallel(int count, const std::function<void(int)> &job);

} // namespace fieldlab
