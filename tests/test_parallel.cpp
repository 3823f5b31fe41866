// The contract of whirl::parallelFor (common/include/whirl/parallel.hpp, on oneTBB): the exception of the lowest
// failing index whatever the thread count, nested loops completing with the serial result, the thread cap
// respected by the loop and by the loops nested in it, the one place that turns 0 threads into a count.
#include <gtest/gtest.h>

#include <tbb/info.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdint>
#include <numeric>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include "whirl/error.hpp"
#include "whirl/parallel.hpp"

using whirl::parallelFor;

namespace {
// the most bodies running at once (each body holds its slot for a moment so that overlaps happen)
struct Concurrency {
    std::atomic<int> now{0}, most{0};
    void enter() {
        const int c = ++now;
        int m = most.load();
        while (c > m && !most.compare_exchange_weak(m, c)) {
        }
    }
    void leave() { --now; }
};
void hold() { std::this_thread::sleep_for(std::chrono::microseconds(300)); }

// a deterministic value per index (the same on any thread)
double work(std::size_t j) {
    double x = 1.0 + static_cast<double>(j);
    for (int k = 0; k < 200; ++k) x = x * 0.999 + 1.0 / (1.0 + x);
    return x;
}
}  // namespace

TEST(ParallelFor, ThreadCountZeroIsTheCoresOfTheProcess) {
    EXPECT_EQ(whirl::threadCount(3), 3);
    EXPECT_EQ(whirl::threadCount(1), 1);
    EXPECT_EQ(whirl::threadCount(0), std::max(1, tbb::info::default_concurrency()));
    EXPECT_EQ(whirl::threadCount(-2), whirl::threadCount(0));
}

TEST(ParallelFor, LowestFailingIndexOfSeveralRethrownAsThrown) {
    // indices 7, 13, 40 and 41 fail with different exception classes; 7 must win under every thread count,
    // also when a later failing index is reached first (13, 40, 41 fail at once, 7 only after a delay)
    for (int threads : {1, 2, 8}) {
        for (int round = 0; round < 5; ++round) {
            std::atomic<int> started{0};
            try {
                parallelFor(
                    64, threads,
                    [&](std::size_t j) {
                        ++started;
                        if (j == 7) {
                            std::this_thread::sleep_for(std::chrono::milliseconds(5));
                            throw whirl::InputError("m.yaml", 7, "k", "index 7");
                        }
                        if (j == 13) throw whirl::Error("index 13");
                        if (j == 40) throw std::runtime_error("index 40");
                        if (j == 41) throw std::logic_error("index 41");
                    },
                    1);
                ADD_FAILURE() << "no exception";
            } catch (const whirl::InputError& e) {
                EXPECT_EQ(e.line(), 7) << threads << " threads";
            } catch (const std::exception& e) {
                ADD_FAILURE() << threads << " threads: " << e.what();
            }
            // no new index after a failure: the first 8 are all that can have started with one thread; with more
            // threads at most those started before a failure was seen (13 fails at once, so 41 is out of reach
            // only if the loop stopped taking indices)
            if (threads == 1)
                EXPECT_EQ(started.load(), 8);
            else
                EXPECT_LT(started.load(), 64) << threads << " threads";
        }
    }
}

TEST(ParallelFor, NestedLoopsCompleteWithTheSerialResult) {
    const std::size_t no = 12, ni = 30;
    std::vector<double> serial(no * ni);
    for (std::size_t i = 0; i < no; ++i)
        for (std::size_t j = 0; j < ni; ++j) serial[i * ni + j] = work(i * ni + j) + static_cast<double>(i);
    for (int outer : {1, 2, 8, 0})
        for (int inner : {1, 2, 8, 0}) {
            std::vector<double> got(no * ni, 0.0);
            parallelFor(no, outer, [&](std::size_t i) {
                parallelFor(ni, inner, [&](std::size_t j) {
                    // a third level: the inner body's value summed by another nested loop (serial result: exact)
                    std::vector<double> part(1, 0.0);
                    parallelFor(1, 0, [&](std::size_t) { part[0] = static_cast<double>(i); });
                    got[i * ni + j] = work(i * ni + j) + part[0];
                });
            });
            EXPECT_EQ(got, serial) << "outer " << outer << " inner " << inner;
        }
}

TEST(ParallelFor, NestedLowestFailingIndexReachesTheCaller) {
    for (int threads : {1, 2, 8}) {
        try {
            parallelFor(6, threads, [&](std::size_t i) {
                parallelFor(10, threads, [&](std::size_t j) {
                    if (i >= 2 && j >= 3) throw whirl::Error("outer " + std::to_string(i) + " inner " + std::to_string(j));
                });
            });
            ADD_FAILURE() << "no exception";
        } catch (const whirl::Error& e) {
            EXPECT_STREQ(e.what(), "outer 2 inner 3") << threads << " threads";
        }
    }
}

TEST(ParallelFor, ThreadCapRespected) {
    for (int threads : {1, 2, 3}) {
        Concurrency c;
        parallelFor(48, threads, [&](std::size_t) {
            c.enter();
            hold();
            c.leave();
        });
        EXPECT_GE(c.most.load(), 1);
        EXPECT_LE(c.most.load(), threads) << threads << " threads";
    }
}

TEST(ParallelFor, ThreadCapOfTheOuterLoopBoundsTheNestedBodies) {
    // outer cap 2: the inner bodies (inner threads 0 = the enclosing cap, or 8 reduced to it) never run more
    // than 2 at once in total; an inner cap of 1 makes each inner loop serial (one inner body per outer body)
    for (int inner : {0, 8, 1}) {
        Concurrency all, per_outer[4];
        parallelFor(4, 2, [&](std::size_t i) {
            parallelFor(16, inner, [&](std::size_t) {
                all.enter();
                per_outer[i].enter();
                hold();
                per_outer[i].leave();
                all.leave();
            });
        });
        EXPECT_LE(all.most.load(), 2) << "inner " << inner;
        for (auto& p : per_outer) EXPECT_LE(p.most.load(), inner == 1 ? 1 : 2) << "inner " << inner;
    }
    // outer loop serial by its cap (threads = 1): nothing nested runs in parallel either
    Concurrency all;
    parallelFor(3, 1, [&](std::size_t) {
        parallelFor(16, 0, [&](std::size_t) {
            all.enter();
            hold();
            all.leave();
        });
    });
    EXPECT_EQ(all.most.load(), 1);
}

TEST(ParallelFor, SerialBelowMinItemsInIndexOrderOnTheCaller) {
    // below min_items the loop runs on the caller's thread in index order
    std::vector<std::size_t> order;
    const auto caller = std::this_thread::get_id();
    bool same = true;
    parallelFor(
        5, 8,
        [&](std::size_t j) {
            order.push_back(j);
            same = same && std::this_thread::get_id() == caller;
        },
        12);
    EXPECT_TRUE(same);
    std::vector<std::size_t> want(5);
    std::iota(want.begin(), want.end(), std::size_t{0});
    EXPECT_EQ(order, want);
}
