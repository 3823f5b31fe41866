// The MPI work queue of a sweep (whirl/study/mpi.hpp). Its threads are std::threads, not whirl::parallelFor: the
// main thread serves MPI (requests, replies, finished reports; MPI_THREAD_FUNNELED) while the `--jobs` threads
// compute points, and parallelFor would block the main thread in the loop.
#include "whirl/study/mpi.hpp"

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdlib>
#include <deque>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#ifdef WHIRL_HAVE_MPI
#define OMPI_SKIP_MPICXX 1  // the C API only (no C++ bindings to link)
#define MPICH_SKIP_MPICXX 1
#include <mpi.h>
#endif

#include "whirl/error.hpp"
#include "whirl/parallel.hpp"

namespace whirl::study::mpi {

bool launched() {
    for (const char* v : {"OMPI_COMM_WORLD_SIZE", "PMIX_RANK", "PMI_RANK", "PMI_SIZE", "MPI_LOCALNRANKS"})
        if (std::getenv(v)) return true;
    return false;
}

#ifndef WHIRL_HAVE_MPI

void init(int*, char***) {
    if (launched()) spdlog::warn("whirl was built without MPI (WHIRL_MPI off): every rank runs the whole command alone");
}
void finalize() {}
int rank() { return 0; }
int size() { return 1; }
void abort(int code) { std::_Exit(code); }
identify::SweepDistributor distributor() { return {}; }
bool announced() { return true; }
void announce(int) {}
int awaitStart() { return 0; }
void work(const identify::SweepPlan&, int) {}

#else

namespace {
bool g_init = false, g_announced = false;
int g_rank = 0, g_size = 1;
constexpr int kTagRequest = 11, kTagReply = 12, kTagFinished = 13;

// One point on the calling queue thread only: the `--jobs` queue threads are the process's parallelism, so the
// point's own runs must not open an arena of all cores each (a nested parallelFor under an outer cap of 1 runs
// serially, whirl/parallel.hpp), as ranks share a node's cores.
void computeAlone(const identify::SweepPlan& plan, std::size_t k) {
    parallelFor(1, 1, [&](std::size_t) { plan.compute(k); });
}

void wait(MPI_Request& r) {  // MPI_Wait without spinning a core (the computing threads need them)
    int flag = 0;
    for (;;) {
        MPI_Test(&r, &flag, MPI_STATUS_IGNORE);
        if (flag) return;
        std::this_thread::sleep_for(std::chrono::microseconds(500));
    }
}

double seconds(std::chrono::steady_clock::time_point t0) {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}
}  // namespace

void init(int* argc, char*** argv) {
    if (!launched()) return;
    int provided = 0;
    MPI_Init_thread(argc, argv, MPI_THREAD_FUNNELED, &provided);  // only the main thread calls MPI
    g_init = true;
    MPI_Comm_rank(MPI_COMM_WORLD, &g_rank);
    MPI_Comm_size(MPI_COMM_WORLD, &g_size);
}

void finalize() {
    if (g_init) MPI_Finalize();
    g_init = false;
}
int rank() { return g_rank; }
int size() { return g_size; }
void abort(int code) {
    if (g_init) MPI_Abort(MPI_COMM_WORLD, code);
    std::_Exit(code);
}

bool announced() { return g_announced; }

void announce(int code) {
    g_announced = true;
    int c = code;
    MPI_Request r;
    MPI_Ibcast(&c, 1, MPI_INT, 0, MPI_COMM_WORLD, &r);
    wait(r);
}

int awaitStart() {
    int c = 0;
    MPI_Request r;
    MPI_Ibcast(&c, 1, MPI_INT, 0, MPI_COMM_WORLD, &r);
    wait(r);
    return c;
}

identify::SweepDistributor distributor() {
    return [](const identify::SweepPlan& plan, const std::vector<std::size_t>& todo, int jobs,
              const std::function<void(std::size_t, double, int)>& done) {
        announce(0);
        const int P = g_size;
        const char* env = std::getenv("WHIRL_MPI_SCHEDULE");
        const std::string schedule = env ? env : "dynamic";
        if (schedule != "dynamic" && schedule != "static" && schedule != "static-nosteal") {
            spdlog::error("WHIRL_MPI_SCHEDULE must be dynamic, static or static-nosteal, not '{}'", schedule);
            abort(2);
        }
        // queues: one (dynamic) or one per rank (static: point k to rank k mod P)
        std::vector<std::deque<std::size_t>> q(schedule == "dynamic" ? 1 : P);
        for (std::size_t k : todo) q[schedule == "dynamic" ? 0 : k % P].push_back(k);
        std::mutex mu;
        auto next = [&](int r) -> long long {
            std::lock_guard<std::mutex> g(mu);
            auto& own = q[q.size() == 1 ? 0 : r];
            if (!own.empty()) {
                const std::size_t k = own.front();
                own.pop_front();
                return static_cast<long long>(k);
            }
            if (schedule != "static") return -1;
            std::size_t victim = 0;  // steal the last point of the longest share
            for (std::size_t i = 1; i < q.size(); ++i)
                if (q[i].size() > q[victim].size()) victim = i;
            if (q[victim].empty()) return -1;
            const std::size_t k = q[victim].back();
            q[victim].pop_back();
            return static_cast<long long>(k);
        };
        std::atomic<bool> failed{false};
        std::atomic<int> code{1};  // the exit code of the first failure (whirl::exitCodeOf: 2 for an input error)
        auto finish = [&](std::size_t k, double dt, int r) {
            try {
                done(k, dt, r);
            } catch (const std::exception& e) {
                spdlog::error("sweep: {}", e.what());
                if (!failed.exchange(true)) code = exitCodeOf(e);
            }
        };
        std::vector<std::thread> threads;
        for (int t = 0; t < jobs; ++t)
            threads.emplace_back([&] {
                while (!failed) {
                    const long long k = next(0);
                    if (k < 0) return;
                    const auto t0 = std::chrono::steady_clock::now();
                    try {
                        computeAlone(plan, static_cast<std::size_t>(k));
                    } catch (const std::exception& e) {
                        spdlog::error("sweep: rank 0: {}: {}", plan.what(static_cast<std::size_t>(k)), e.what());
                        if (!failed.exchange(true)) code = exitCodeOf(e);
                        return;
                    }
                    finish(static_cast<std::size_t>(k), seconds(t0), 0);
                }
            });
        int finished = 0;
        while (finished < P - 1 && !failed) {
            int flag = 0;
            MPI_Status st;
            MPI_Iprobe(MPI_ANY_SOURCE, MPI_ANY_TAG, MPI_COMM_WORLD, &flag, &st);
            if (!flag) {
                std::this_thread::sleep_for(std::chrono::microseconds(500));
                continue;
            }
            double msg[2] = {-1, 0};
            MPI_Recv(msg, 2, MPI_DOUBLE, st.MPI_SOURCE, st.MPI_TAG, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
            if (st.MPI_TAG == kTagFinished) {
                ++finished;
                continue;
            }
            if (msg[0] >= 0) finish(static_cast<std::size_t>(msg[0]), msg[1], st.MPI_SOURCE);
            long long k = next(st.MPI_SOURCE);
            MPI_Send(&k, 1, MPI_LONG_LONG, st.MPI_SOURCE, kTagReply, MPI_COMM_WORLD);
        }
        for (auto& t : threads) t.join();
        if (failed) abort(code);
    };
}

void work(const identify::SweepPlan& plan, int jobs) {
    std::mutex mu;
    std::condition_variable cv;
    std::deque<std::size_t> q;
    std::deque<std::pair<std::size_t, double>> finished;
    bool closed = false;
    std::atomic<bool> failed{false};
    std::atomic<int> code{1};  // the exit code of the first failure (whirl::exitCodeOf)
    std::vector<std::thread> threads;
    for (int t = 0; t < jobs; ++t)
        threads.emplace_back([&] {
            for (;;) {
                std::size_t k = 0;
                {
                    std::unique_lock<std::mutex> l(mu);
                    cv.wait(l, [&] { return closed || !q.empty(); });
                    if (q.empty()) return;
                    k = q.front();
                    q.pop_front();
                }
                const auto t0 = std::chrono::steady_clock::now();
                try {
                    computeAlone(plan, k);
                } catch (const std::exception& e) {
                    spdlog::error("sweep: rank {}: {}: {}", g_rank, plan.what(k), e.what());
                    if (!failed.exchange(true)) code = exitCodeOf(e);
                    cv.notify_all();
                    return;
                }
                std::lock_guard<std::mutex> l(mu);
                finished.emplace_back(k, seconds(t0));
                cv.notify_all();
            }
        });
    int stopped = 0;
    auto ask = [&](double k, double dt) {  // report point k (or none: -1), get the next one
        double msg[2] = {k, dt};
        MPI_Send(msg, 2, MPI_DOUBLE, 0, kTagRequest, MPI_COMM_WORLD);
        long long next = -1;
        MPI_Request r;
        MPI_Irecv(&next, 1, MPI_LONG_LONG, 0, kTagReply, MPI_COMM_WORLD, &r);
        wait(r);
        std::lock_guard<std::mutex> l(mu);
        if (next >= 0) q.push_back(static_cast<std::size_t>(next));
        else ++stopped;
        cv.notify_all();
    };
    for (int s = 0; s < jobs; ++s) ask(-1, 0);
    while (stopped < jobs) {
        std::pair<std::size_t, double> f;
        {
            std::unique_lock<std::mutex> l(mu);
            cv.wait(l, [&] { return failed || !finished.empty(); });
            if (failed) {
                l.unlock();
                abort(code);
            }
            f = finished.front();
            finished.pop_front();
        }
        ask(static_cast<double>(f.first), f.second);
    }
    {
        std::lock_guard<std::mutex> l(mu);
        closed = true;
    }
    cv.notify_all();
    for (auto& t : threads) t.join();
    double fin[2] = {-1, 0};
    MPI_Send(fin, 2, MPI_DOUBLE, 0, kTagFinished, MPI_COMM_WORLD);
}

#endif

}  // namespace whirl::study::mpi
