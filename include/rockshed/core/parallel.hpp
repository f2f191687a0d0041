#pragma once
// A small deterministic parallel-for on std::thread, for the batch runner and the
// Monte Carlo. Work items are independent and write only to their own slot, so the
// result does not depend on the number of threads or on which thread ran an item:
// threads only decide *when* an item runs, never *what* it computes.
#include <algorithm>
#include <atomic>
#include <cstddef>
#include <exception>
#include <mutex>
#include <thread>
#include <vector>

namespace rockshed::core {

/// The default number of worker threads: std::thread::hardware_concurrency(), or 1
/// when the platform cannot tell.
inline unsigned default_jobs() {
    const unsigned n = std::thread::hardware_concurrency();
    return n == 0 ? 1u : n;
}

/// Calls body(i) for every i in [0, count), on up to `jobs` threads (0 = default_jobs()).
/// Items are handed out in chunks of `chunk` consecutive indices from a shared counter
/// (dynamic scheduling: a slow item does not hold up a whole static share).
/// If bodies throw, the exception of the lowest index is rethrown after all threads
/// have joined (so the error reported does not depend on the thread count either);
/// items after a failing chunk may or may not have run.
template <class Body>
void parallel_for(std::size_t count, unsigned jobs, Body&& body, std::size_t chunk = 1) {
    if (count == 0)
        return;
    if (jobs == 0)
        jobs = default_jobs();
    chunk = std::max<std::size_t>(chunk, 1);
    const std::size_t chunks = (count + chunk - 1) / chunk;
    const unsigned threads = static_cast<unsigned>(std::min<std::size_t>(jobs, chunks));

    std::atomic<std::size_t> next{0};
    std::atomic<bool> failed{false};
    std::mutex error_mutex;
    std::exception_ptr first_error;
    std::size_t first_error_index = count;

    auto worker = [&] {
        for (;;) {
            if (failed.load(std::memory_order_relaxed))
                return;
            const std::size_t c = next.fetch_add(1, std::memory_order_relaxed);
            if (c >= chunks)
                return;
            const std::size_t begin = c * chunk;
            const std::size_t end = std::min(count, begin + chunk);
            for (std::size_t i = begin; i < end; ++i) {
                try {
                    body(i);
                } catch (...) {
                    const std::lock_guard<std::mutex> lock(error_mutex);
                    if (i < first_error_index) {
                        first_error_index = i;
                        first_error = std::current_exception();
                    }
                    failed.store(true, std::memory_order_relaxed);
                    break;
                }
            }
        }
    };

    if (threads <= 1) {
        worker();
    } else {
        std::vector<std::thread> pool;
        pool.reserve(threads - 1);
        for (unsigned t = 1; t < threads; ++t)
            pool.emplace_back(worker);
        worker();
        for (auto& th : pool)
            th.join();
    }
    if (first_error)
        std::rethrow_exception(first_error);
}

} // namespace rockshed::core
