// parallelFor on oneTBB (parallel.hpp): the j handed out in increasing order by one atomic counter to at most
// `cap` lanes, the lanes TBB tasks. The outermost call opens a tbb::task_arena of the cap; a call from a body
// (nested) runs its lanes in the enclosing arena, isolated, its cap at most the enclosing one.
#include "whirl/parallel.hpp"

#include <tbb/blocked_range.h>
#include <tbb/info.h>
#include <tbb/parallel_for.h>
#include <tbb/partitioner.h>
#include <tbb/task_arena.h>

#include <algorithm>
#include <atomic>
#include <exception>
#include <limits>
#include <mutex>

namespace whirl {

namespace {
// The loop this thread is running a body of: its cap (0: none) and whether the thread runs it in a task_arena
// opened by parallelFor (false: a serial loop on the caller's thread).
struct Enclosing {
    int cap = 0;
    bool in_arena = false;
};
thread_local Enclosing t_enclosing;

// t_enclosing for a scope, restored on the way out (exceptions too; TBB threads run many lanes)
class EnclosingScope {
public:
    EnclosingScope(int cap, bool in_arena) : saved_(t_enclosing) { t_enclosing = {cap, in_arena}; }
    ~EnclosingScope() { t_enclosing = saved_; }
    EnclosingScope(const EnclosingScope&) = delete;
    EnclosingScope& operator=(const EnclosingScope&) = delete;

private:
    Enclosing saved_;
};
}  // namespace

int threadCount(int threads) { return threads > 0 ? threads : std::max(1, tbb::info::default_concurrency()); }

namespace detail {

void parallelForImpl(std::size_t n, int threads, IndexBody body, std::size_t min_items) {
    if (n == 0) return;
    const Enclosing outer = t_enclosing;
    // the cap of this loop and of the loops nested in it
    const int cap = outer.cap > 0 ? (threads > 0 ? std::min(threads, outer.cap) : outer.cap) : threadCount(threads);
    const std::size_t lanes = std::min<std::size_t>(static_cast<std::size_t>(cap), n);
    if (lanes <= 1 || n < min_items) {  // serial, on this thread; the exception propagates as thrown
        EnclosingScope scope(cap, outer.in_arena);
        for (std::size_t j = 0; j < n; ++j) body.call(body.f, j);
        return;
    }
    std::atomic<std::size_t> next{0};
    std::exception_ptr err;
    std::size_t err_j = n;
    std::mutex err_mutex;
    auto lane = [&] {
        EnclosingScope scope(cap, true);
        for (;;) {
            const std::size_t j = next.fetch_add(1);
            if (j >= n) return;
            try {
                body.call(body.f, j);
            } catch (...) {
                std::lock_guard<std::mutex> lock(err_mutex);
                if (j < err_j) {
                    err = std::current_exception();
                    err_j = j;
                }
                next = n;  // no new j starts (every j below this one has started: they are handed out in order)
                return;
            }
        }
    };
    // one task per lane (simple_partitioner, grain 1); the caller's thread runs lanes too while it waits
    auto run = [&] {
        tbb::parallel_for(
            tbb::blocked_range<std::size_t>(0, lanes, 1),
            [&](const tbb::blocked_range<std::size_t>& r) {
                for (std::size_t l = r.begin(); l != r.end(); ++l) lane();
            },
            tbb::simple_partitioner());
    };
    if (outer.in_arena) {
        tbb::this_task_arena::isolate(run);
    } else {
        // no more threads than cores (TBB has no more workers: a larger request only draws its warning)
        tbb::task_arena arena(std::min(cap, threadCount(0)));
        arena.execute(run);
    }
    if (err) std::rethrow_exception(err);
}

}  // namespace detail
}  // namespace whirl
