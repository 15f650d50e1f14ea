#include "../src/chunk_workers.hpp"

#include <gtest/gtest.h>

#include <atomic>
#include <mutex>
#include <set>
#include <thread>

namespace {

using grasp::selection::ChunkWorkers;

TEST(ChunkWorkers, RunsEveryChunkOnceOnThreadsThatOutliveTheRun) {
    ChunkWorkers workers;
    std::mutex mutex;
    std::set<std::thread::id> threads;
    for (int round = 0; round < 200; ++round) {
        const std::size_t count = 1 + static_cast<std::size_t>(round % 4);
        std::vector<std::atomic<int>> calls(count);
        workers.run(count, [&](std::size_t chunk) {
            ++calls[chunk];
            const std::lock_guard lock(mutex);
            threads.insert(std::this_thread::get_id());
        });
        for (std::size_t c = 0; c < count; ++c) ASSERT_EQ(calls[c], 1) << "round " << round << ", chunk " << c;
    }
    EXPECT_LE(threads.size(), 4U) << "the caller and at most three workers, whatever the number of runs";
}

TEST(ChunkWorkers, NoChunksIsNoCall) {
    ChunkWorkers workers;
    bool called = false;
    workers.run(0, [&](std::size_t) { called = true; });
    EXPECT_FALSE(called);
}

}  // namespace
