// Threads that live as long as a selector and score the chunks of a thread-safe stage's batch, so that no thread is
// started per chunk. Private to core/selection/src.
#pragma once

#include <condition_variable>
#include <cstddef>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

namespace grasp::selection {

class ChunkWorkers {
public:
    ChunkWorkers() = default;
    ~ChunkWorkers();
    ChunkWorkers(const ChunkWorkers&) = delete;
    ChunkWorkers& operator=(const ChunkWorkers&) = delete;

    // Calls task(c) once for every c in [0, count), on the calling thread and up to count - 1 workers (started the
    // first time that many are needed), and returns when all calls have. `task` must not throw. One run at a time.
    void run(std::size_t count, const std::function<void(std::size_t)>& task);

private:
    // Takes and runs chunks of the current run until none is left; called with `lock` held.
    void take_chunks(std::unique_lock<std::mutex>& lock);
    void work();

    std::mutex mutex_;
    std::condition_variable wake_, finished_;
    const std::function<void(std::size_t)>* task_ = nullptr;
    std::size_t next_ = 0, count_ = 0, unfinished_ = 0;
    bool stopping_ = false;
    std::vector<std::thread> threads_;
};

}  // namespace grasp::selection
