#include "sweep/sweep_mpi.hpp"

#include <mpi.h>

#include <chrono>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <deque>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

namespace rfem::app::sweep {
namespace {

// Messages. Rank 0 → worker: kWork (one uint64 point index) or kStop (none).
// Worker → rank 0: kResult (the point index as 8 bytes, then its CSV row).
constexpr int kWork = 1, kStop = 2, kResult = 3;
// Points a worker holds at once: one running, one queued, so it never waits for rank 0 while
// rank 0 runs a point of its own.
constexpr int kPointsInFlight = 2;

void sendResult(std::uint64_t point, const std::string& line) {
    std::vector<char> message(8 + line.size());
    std::memcpy(message.data(), &point, 8);
    std::memcpy(message.data() + 8, line.data(), line.size());
    MPI_Send(message.data(), static_cast<int>(message.size()), MPI_CHAR, 0, kResult, MPI_COMM_WORLD);
}

size_t work(const studies::SweepStudy& study, const std::atomic<bool>* interrupt) {
    size_t ran = 0;
    for (;;) {
        std::uint64_t point = 0;
        MPI_Status status;
        MPI_Recv(&point, 1, MPI_UINT64_T, 0, MPI_ANY_TAG, MPI_COMM_WORLD, &status);
        if (status.MPI_TAG == kStop) return ran;
        sendResult(point, study.runPoint(static_cast<size_t>(point), interrupt));
        ++ran;
    }
}

}  // namespace

bool mpiBuiltIn() { return true; }

MpiSession::MpiSession() {
    int initialised = 0;
    MPI_Initialized(&initialised);
    if (!initialised) MPI_Init(nullptr, nullptr);
    MPI_Comm_rank(MPI_COMM_WORLD, &rank_);
    MPI_Comm_size(MPI_COMM_WORLD, &size_);
}

MpiSession::~MpiSession() { MPI_Finalize(); }

int MpiSession::agree(int status) const {
    MPI_Bcast(&status, 1, MPI_INT, 0, MPI_COMM_WORLD);
    return status;
}

size_t serve(const MpiSession& session, const studies::SweepStudy& study, studies::SweepStore& store,
             const studies::SweepRunOptions& options);

size_t runSweepMpi(const MpiSession& session, const studies::SweepStudy& study, studies::SweepStore& store,
                   const studies::SweepRunOptions& options) {
    if (session.rank() != 0) return work(study, options.interrupt);
    try {
        return serve(session, study, store, options);
    } catch (const std::exception& e) {
        // the other ranks wait for points: end the whole job rather than leave them waiting
        std::fprintf(stderr, "rfem sweep: %s\n", e.what());
        MPI_Abort(MPI_COMM_WORLD, 2);
        throw;
    }
}

// Rank 0: hands out the points, runs some itself, stores every row.
size_t serve(const MpiSession& session, const studies::SweepStudy& study, studies::SweepStore& store,
             const studies::SweepRunOptions& options) {

    std::deque<size_t> pending;
    for (size_t p : store.pending()) pending.push_back(p);
    const int workers = session.size() - 1;
    std::vector<int> inFlight(static_cast<size_t>(session.size()), 0);
    std::vector<bool> stopped(static_cast<size_t>(session.size()), false);
    int running = workers;  // workers not yet told to stop
    size_t ran = 0;
    const auto interrupted = [&] { return options.interrupt && *options.interrupt; };
    const auto handOut = [&](int worker) {
        if (!pending.empty() && !interrupted()) {
            std::uint64_t point = pending.front();
            pending.pop_front();
            MPI_Send(&point, 1, MPI_UINT64_T, worker, kWork, MPI_COMM_WORLD);
            ++inFlight[static_cast<size_t>(worker)];
        } else if (!stopped[static_cast<size_t>(worker)]) {
            MPI_Send(nullptr, 0, MPI_UINT64_T, worker, kStop, MPI_COMM_WORLD);
            stopped[static_cast<size_t>(worker)] = true;
            --running;
        }
    };
    const auto stored = [&](size_t point, std::string line) {
        store.record(point, std::move(line));
        if (options.progress) options.progress(store.doneCount(), study.size());
    };
    for (int w = 1; w <= workers; ++w)
        for (int k = 0; k < kPointsInFlight; ++k)
            if (!pending.empty() || k == 0) handOut(w);
    for (;;) {
        // serve every result waiting: store it, hand its rank the next point (or stop it)
        for (;;) {
            int flag = 0;
            MPI_Status status;
            MPI_Iprobe(MPI_ANY_SOURCE, kResult, MPI_COMM_WORLD, &flag, &status);
            if (!flag) break;
            int bytes = 0;
            MPI_Get_count(&status, MPI_CHAR, &bytes);
            std::vector<char> message(static_cast<size_t>(bytes));
            MPI_Recv(message.data(), bytes, MPI_CHAR, status.MPI_SOURCE, kResult, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
            std::uint64_t point = 0;
            std::memcpy(&point, message.data(), 8);
            --inFlight[static_cast<size_t>(status.MPI_SOURCE)];
            if (!interrupted()) stored(static_cast<size_t>(point), std::string(message.data() + 8, message.size() - 8));
            if (inFlight[static_cast<size_t>(status.MPI_SOURCE)] < kPointsInFlight) handOut(status.MPI_SOURCE);
        }
        bool outstanding = running > 0;
        for (int w = 1; w <= workers; ++w) outstanding |= inFlight[static_cast<size_t>(w)] > 0;
        if (!pending.empty() && !interrupted()) {
            // a point of rank 0's own, between messages
            const size_t point = pending.front();
            pending.pop_front();
            std::string line = study.runPoint(point, options.interrupt);
            if (!interrupted()) stored(point, std::move(line)), ++ran;
        } else if (outstanding) {
            for (int w = 1; w <= workers; ++w)
                if (inFlight[static_cast<size_t>(w)] == 0) handOut(w);  // nothing left for it: stop it
            std::this_thread::sleep_for(std::chrono::microseconds(200));
        } else {
            break;
        }
    }
    store.flush();
    return ran;
}

}  // namespace rfem::app::sweep
