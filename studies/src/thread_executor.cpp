#include "rfem/studies/thread_executor.hpp"

#include <pthread.h>
#include <time.h>

#include <atomic>
#include <chrono>
#include <memory>
#include <mutex>
#include <thread>

namespace rfem::studies {
namespace {

double cpuSecondsOf(clockid_t clock) {
    timespec ts{};
    clock_gettime(clock, &ts);
    return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

class WorkerSlot final : public RunBudget {
public:
    std::atomic<bool> cancel{false};

    void bindToCurrentThread() {
        std::lock_guard<std::mutex> lock(mutex_);
        pthread_getcpuclockid(pthread_self(), &clock_);
    }
    // the budget of the runs of the task this worker starts now
    void setBudget(double seconds) {
        std::lock_guard<std::mutex> lock(mutex_);
        budgetSeconds_ = seconds;
    }
    const std::atomic<bool>* start(bool budgeted) override {
        std::lock_guard<std::mutex> lock(mutex_);
        cancel = false;
        armed_ = budgeted;
        startCpu_ = cpuSecondsOf(clock_);
        return &cancel;
    }
    void finish() override {
        std::lock_guard<std::mutex> lock(mutex_);
        armed_ = false;
    }
    // Called by the watchdog. The worker thread lives until every slot is unbound, so its
    // clock stays valid while armed.
    void enforce() {
        std::lock_guard<std::mutex> lock(mutex_);
        if (armed_ && cpuSecondsOf(clock_) - startCpu_ > budgetSeconds_) cancel = true;
    }

private:
    std::mutex mutex_;
    clockid_t clock_{};
    bool armed_ = false;
    double startCpu_ = 0.0;
    double budgetSeconds_ = 0.0;
};

}  // namespace

std::vector<std::vector<RunOutcome>> ThreadExecutor::run(const std::vector<BudgetedTask>& tasks) {
    std::vector<std::vector<RunOutcome>> outcomes(tasks.size());
    std::vector<std::unique_ptr<WorkerSlot>> slots;
    for (int k = 0; k < workers_; ++k) slots.push_back(std::make_unique<WorkerSlot>());
    std::atomic<size_t> next{0};
    std::atomic<bool> allDone{false};

    std::thread watchdog([&] {
        while (!allDone) {
            for (auto& slot : slots) slot->enforce();
            std::this_thread::sleep_for(std::chrono::milliseconds(20));
        }
    });
    std::vector<std::thread> threads;
    for (int k = 0; k < workers_; ++k)
        threads.emplace_back([&, k] {
            slots[k]->bindToCurrentThread();
            for (size_t i = next++; i < tasks.size(); i = next++) {
                slots[k]->setBudget(tasks[i].budgetSeconds);
                outcomes[i] = tasks[i].run(*slots[k]);
            }
        });
    for (std::thread& t : threads) t.join();
    allDone = true;
    watchdog.join();
    return outcomes;
}

}  // namespace rfem::studies
