// The one parallel loop of Whirl (flutter solvers and maps, identification runs and points, sweeps, validation,
// the simulator's blade groups, DLM influence rows), on oneTBB's thread pool (common/src/parallel.cpp).
#pragma once

#include <cstddef>

namespace whirl {

// The one place that turns a thread count of 0 ("all cores") into a number: threads > 0 is itself; 0 (or less)
// is the cores this process may use (oneTBB's default concurrency: the affinity mask, not only the machine).
int threadCount(int threads);

namespace detail {
// f(j) behind a pointer (no allocation, no TBB in this header)
struct IndexBody {
    void* f;
    void (*call)(void* f, std::size_t j);
};
void parallelForImpl(std::size_t n, int threads, IndexBody body, std::size_t min_items);
}  // namespace detail

// Runs f(j) for j in [0, n) on up to `threads` threads (0: all cores, threadCount). Each j is computed by the same
// code whatever the thread, so results do not depend on the thread count. Rethrows the exception of the lowest
// j that failed, as it was thrown (std::exception_ptr: its class, and so the exit code, kept), the same whatever
// the thread count; no new j starts after a failure (the j are handed out in increasing order, so every j below
// a failing one has started by then, and the lowest failing j is always found; the bodies' exceptions never reach
// TBB, so no TBB cancellation is involved: the j already running finish).
// min_items: below it the loop runs serially (a task costs more than a few small Newton solves).
// Nesting: `threads` caps this loop and every parallelFor nested in its bodies (a nested call with threads = 0
// takes the enclosing cap, a larger count is reduced to it, threads = 1 is serial). The outermost call runs in a
// tbb::task_arena of that concurrency; nested calls share its threads (no new threads, no oversubscription), each
// running at most its own cap of bodies at once, and a thread waiting for a nested loop only takes that loop's
// work (tbb::this_task_arena::isolate: no body starts on top of an unfinished one of an outer loop).
template <class F>
void parallelFor(std::size_t n, int threads, F f, std::size_t min_items = 1) {
    detail::parallelForImpl(n, threads, {&f, [](void* p, std::size_t j) { (*static_cast<F*>(p))(j); }}, min_items);
}

}  // namespace whirl
