#include "render/paint_threads.h"

#include <QSemaphore>
#include <QThread>
#include <QThreadPool>

#include <algorithm>
#include <atomic>
#include <exception>
#include <mutex>

namespace fieldlab {

namespace {

/// The helpers: one fewer than the cores (the calling thread is the other).
QThreadPool &helperPool()
{
    static QThreadPool pool;
    static std::once_flag configured;
    std::call_once(configured, [] { pool.setMaxThreadCount(std::max(1, QThread::idealThreadCount() - 1)); });
    return pool;
}

} // namespace

void runInParallel(int count, const std::function<void(int)> &job)
{
    if (count <= 0)
        return;
    std::atomic<int> next{0};
    std::exception_ptr failure;
    std::mutex failureMutex;
    auto work = [&] {
        for (int i; (i = next.fetch_add(1)) < count;) {
            try {
                job(i);
            } catch (...) {
                const std::lock_guard lock(failureMutex);
                if (!failure)
                    failure = std::current_exception();
            }
        }
    };
    QThreadPool &pool = helperPool();
    const int helpers = std::min(count - 1, QThread::idealThreadCount() - 1);
    QSemaphore finished;
    for (int k = 0; k < helpers; ++k)
        pool.start([&] {
            work();
            finished.release();
        });
    work();
    finished.acquire(std::max(0, helpers));
    if (failure)
        std::rethrow_exception(failure);
}

} // namespace fieldlab
