#include "chunk_workers.hpp"

namespace grasp::selection {

ChunkWorkers::~ChunkWorkers() {
    {
        const std::lock_guard lock(mutex_);
        stopping_ = true;
    }
    wake_.notify_all();
    for (std::thread& thread : threads_) thread.join();
}

void ChunkWorkers::run(std::size_t count, const std::function<void(std::size_t)>& task) {
    if (count <= 1) {
        if (count == 1) task(0);
        return;
    }
    while (threads_.size() < count - 1) threads_.emplace_back([this] { work(); });
    std::unique_lock lock(mutex_);
    task_ = &task;
    next_ = 0;
    count_ = count;
    unfinished_ = count;
    wake_.notify_all();
    take_chunks(lock);
    finished_.wait(lock, [&] { return unfinished_ == 0; });
    task_ = nullptr;
}

void ChunkWorkers::take_chunks(std::unique_lock<std::mutex>& lock) {
    while (task_ != nullptr && next_ < count_) {
        const std::size_t chunk = next_++;
        const auto* task = task_;
        lock.unlock();
        (*task)(chunk);
        lock.lock();
        if (--unfinished_ == 0) finished_.notify_all();
    }
}

void ChunkWorkers::work() {
    std::unique_lock lock(mutex_);
    for (;;) {
        wake_.wait(lock, [&] { return stopping_ || (task_ != nullptr && next_ < count_); });
        if (stopping_) return;
        take_chunks(lock);
    }
}

}  // namespace grasp::selection
