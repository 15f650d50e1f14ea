// graspd (docs/domain.md §4, thesis §4.1.3): one event loop that runs a mimic-grasping session with the handler tool
// and serves the selection cascade to robots. Blocking plugin calls (pose acquisition, selection) run on a small worker
// pool; the loop never waits on them. The tool's save request is answered only after the grasp is in the journal
// (fsync) and the exported dataset (atomic rename).
#pragma once

#include <grasp/daemon/config.hpp>

#include <memory>
#include <string>
#include <vector>

namespace grasp::daemon {

class Daemon {
public:
    Daemon(DaemonConfig config, plugins::Catalog catalog);
    ~Daemon();
    Daemon(const Daemon&) = delete;
    Daemon& operator=(const Daemon&) = delete;

    // Runs until SIGINT or SIGTERM, or a fatal error; the terminators have run and every child process has ended
    // when it returns. Returns the exit code: 0 after a signal, 1 after a fatal error.
    int run();

    // Every endpoint of the API as "METHOD /pattern" (web/routes.hpp), from the table it routes by; the WebSocket
    // event stream (GET /events/stream) is the HTTP layer's own.
    static std::vector<std::string> endpoints();

private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

}  // namespace grasp::daemon
