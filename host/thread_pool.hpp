// A fixed pool of worker threads that runs an indexed job over 0..n-1 and
// waits for all of it: how the host evaluates a leg's dive profiles in
// parallel, as the paper did. The onboard side costs them sequentially.
#pragma once

#include <condition_variable>
#include <cstddef>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

namespace glidepath {

class ThreadPool {
public:
    // Starts `threads` workers (at least 1).
    explicit ThreadPool(std::size_t threads);
    ~ThreadPool();
    ThreadPool(const ThreadPool&) = delete;
    ThreadPool& operator=(const ThreadPool&) = delete;

    // Runs job(i) for every i in [0, n) across the workers; returns when all
    // are done. Not reentrant.
    void run(std::size_t n, const std::function<void(std::size_t)>& job);
    std::size_t size() const { return workers_.size(); }

private:
    void work();
    std::vector<std::thread> workers_;
    std::mutex mutex_;
    std::condition_variable wake_, done_;
    const std::function<void(std::size_t)>* job_ = nullptr;
    std::size_t next_ = 0, count_ = 0, finished_ = 0, generation_ = 0;
    bool stopping_ = false;
};

}  // namespace glidepath
