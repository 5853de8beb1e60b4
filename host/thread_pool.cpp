#include "thread_pool.hpp"

namespace glidepath {

ThreadPool::ThreadPool(std::size_t threads) {
    if (threads == 0) threads = 1;
    for (std::size_t i = 0; i < threads; ++i) workers_.emplace_back([this] { work(); });
}

ThreadPool::~ThreadPool() {
    {
        std::lock_guard<std::mutex> lock(mutex_);
        stopping_ = true;
    }
    wake_.notify_all();
    for (std::thread& worker : workers_) worker.join();
}

void ThreadPool::run(std::size_t n, const std::function<void(std::size_t)>& job) {
    if (n == 0) return;
    std::unique_lock<std::mutex> lock(mutex_);
    job_ = &job;
    next_ = 0;
    count_ = n;
    finished_ = 0;
    ++generation_;
    wake_.notify_all();
    done_.wait(lock, [this] { return finished_ == count_; });
    job_ = nullptr;
}

void ThreadPool::work() {
    std::size_t seen_generation = 0;
    std::unique_lock<std::mutex> lock(mutex_);
    for (;;) {
        wake_.wait(lock, [&] { return stopping_ || (generation_ != seen_generation && job_ != nullptr && next_ < count_); });
        if (stopping_) return;
        while (job_ != nullptr && next_ < count_) {
            const std::size_t index = next_++;
            const std::function<void(std::size_t)>* job = job_;
            lock.unlock();
            (*job)(index);
            lock.lock();
            if (++finished_ == count_) done_.notify_all();
        }
        seen_generation = generation_;
    }
}

}  // namespace glidepath
