#include <grasp/web/event_hub.hpp>

#include <boost/asio/io_context.hpp>
#include <gtest/gtest.h>
#include <spdlog/logger.h>

#include <thread>

namespace {

using grasp::web::EventHub;
using nlohmann::json;

TEST(EventHub, EventsAreNumberedFromOneStampedAndKeptInABoundedBacklog) {
    EventHub hub(3);
    for (int i = 0; i < 5; ++i) hub.publish({{"event", "tick"}, {"i", i}});
    ASSERT_EQ(hub.backlog().size(), 3u) << "the oldest go first";
    EXPECT_EQ(hub.backlog().front()["i"], 2);
    EXPECT_EQ(hub.backlog().front()["seq"], 3);
    EXPECT_EQ(hub.backlog().back()["seq"], 5);
    EXPECT_GT(hub.backlog().back()["time"].get<double>(), 1.7e9) << "Unix seconds";
}

TEST(EventHub, EverySubscriberHearsEachEventUntilItUnsubscribesEvenFromItsOwnCall) {
    EventHub hub;
    std::vector<uint64_t> first, second;
    std::size_t second_id = 0;
    hub.subscribe([&](const json& e) { first.push_back(e["seq"]); });
    second_id = hub.subscribe([&](const json& e) {
        second.push_back(e["seq"]);
        hub.unsubscribe(second_id);  // a stream that closes while it is being written to
    });
    hub.publish({{"event", "a"}});
    hub.publish({{"event", "b"}});
    EXPECT_EQ(first, (std::vector<uint64_t>{1, 2}));
    EXPECT_EQ(second, (std::vector<uint64_t>{1}));
}

TEST(EventHub, AnAnnouncementCarriesItsKindTextAndData) {
    EventHub hub;
    hub.announce("grasp_taught", "grasp 3 stored", {{"sequence", 3}});
    const json& e = hub.backlog().back();
    EXPECT_EQ(e["event"], "grasp_taught");
    EXPECT_EQ(e["message"], "grasp 3 stored");
    EXPECT_EQ(e["sequence"], 3);
}

TEST(EventHub, TheLogSinkPublishesInfoAndAboveOnTheEventLoopFromAnyThread) {
    boost::asio::io_context io;
    EventHub hub;
    spdlog::logger logger("test", grasp::web::make_event_log_sink(io, hub));
    logger.set_level(spdlog::level::debug);
    std::thread other([&] {
        logger.debug("too quiet");
        logger.warn("the tracker is {} ms late", 40);
    });
    other.join();
    EXPECT_TRUE(hub.backlog().empty()) << "nothing is published off the loop";
    io.run();
    ASSERT_EQ(hub.backlog().size(), 1u);
    EXPECT_EQ(hub.backlog()[0]["event"], "log");
    EXPECT_EQ(hub.backlog()[0]["level"], "warning");
    EXPECT_EQ(hub.backlog()[0]["message"], "the tracker is 40 ms late");
}

}  // namespace
