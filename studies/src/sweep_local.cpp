#include "rfem/studies/sweep_local.hpp"

#include <mutex>
#include <stdexcept>
#include <string>

#include "rfem/studies/thread_executor.hpp"

namespace rfem::studies {

size_t runSweepLocal(const SweepStudy& study, SweepStore& store, const SweepRunOptions& options) {
    const std::vector<size_t> pending = store.pending();
    std::atomic<bool> stop{false};
    std::atomic<size_t> started{0}, ran{0};
    std::mutex progressMutex, errorMutex;
    std::string error;  // the first failure to write the CSV (a task must not throw)
    std::vector<BudgetedTask> tasks;
    tasks.reserve(pending.size());
    for (const size_t point : pending)
        tasks.push_back({0.0, [&, point](RunBudget&) -> std::vector<RunOutcome> {
                             if (stop || (options.interrupt && *options.interrupt)) return {};
                             if (options.stopAfter > 0 && started++ >= options.stopAfter) {
                                 stop = true;
                                 return {};
                             }
                             const std::string line = study.runPoint(point, options.interrupt);
                             if (options.interrupt && *options.interrupt) return {};  // cancelled: not a row
                             try {
                                 store.record(point, line);
                             } catch (const std::exception& e) {  // the CSV cannot be written: stop
                                 std::lock_guard<std::mutex> lock(errorMutex);
                                 if (error.empty()) error = e.what();
                                 stop = true;
                                 return {};
                             }
                             ++ran;
                             if (options.progress) {
                                 std::lock_guard<std::mutex> lock(progressMutex);
                                 options.progress(store.doneCount(), study.size());
                             }
                             return {};
                         }});
    ThreadExecutor(options.jobs).run(tasks);
    if (!error.empty()) throw std::runtime_error(error);
    store.flush();
    return ran;
}

}  // namespace rfem::studies
