// A deterministic parallel loop (flutter solvers, identification runs, sweeps).
#pragma once

#include <algorithm>
#include <atomic>
#include <cstddef>
#include <exception>
#include <mutex>
#include <thread>
#include <vector>

namespace whirl {
// Runs f(j) for j in [0, n) on up to `threads` threads (0: all cores). Each j is computed by the same
// code whatever the thread, so results do not depend on the thread count. Rethrows the exception of the lowest
// j that failed, as it was thrown (std::exception_ptr: its class, and so the exit code, kept), the same whatever
// the thread count; no new j starts after a failure.
// min_items: below it the loop runs serially (a thread start costs more than a few small Newton solves).
template <class F>
void parallelFor(std::size_t n, int threads, F f, std::size_t min_items = 1) {
    unsigned nt = threads > 0 ? static_cast<unsigned>(threads) : std::max(1u, std::thread::hardware_concurrency());
    nt = static_cast<unsigned>(std::min<std::size_t>(nt, n));
    if (n < min_items) nt = 1;
    if (nt <= 1) {
        for (std::size_t j = 0; j < n; ++j) f(j);
        return;
    }
    std::atomic<std::size_t> next{0};
    std::exception_ptr err;
    std::size_t err_j = n;
    std::mutex errMutex;
    auto work = [&] {
        for (;;) {
            const std::size_t j = next.fetch_add(1);
            if (j >= n) return;
            try {
                f(j);
            } catch (...) {
                std::lock_guard<std::mutex> lock(errMutex);
                if (j < err_j) {
                    err = std::current_exception();
                    err_j = j;
                }
                next = n;
                return;
            }
        }
    };
    std::vector<std::thread> pool;
    for (unsigned t = 1; t < nt; ++t) pool.emplace_back(work);
    work();
    for (auto& t : pool) t.join();
    if (err) std::rethrow_exception(err);
}

}  // namespace whirl
