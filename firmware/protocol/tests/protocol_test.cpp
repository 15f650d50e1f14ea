#include "handler_protocol.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <random>
#include <vector>

using namespace handler_protocol;

namespace {

Message make(uint8_t kind, uint8_t seq, std::vector<uint8_t> payload) {
    Message m;
    m.type = kind;
    m.seq = seq;
    m.length = static_cast<uint8_t>(payload.size());
    for (std::size_t i = 0; i < payload.size(); ++i) m.payload[i] = payload[i];
    return m;
}

std::vector<uint8_t> frame_of(const Message& m) {
    std::vector<uint8_t> out(max_frame);
    out.resize(encode(m, out.data(), static_cast<uint16_t>(out.size())));
    return out;
}

std::vector<Message> decode_all(const std::vector<uint8_t>& bytes, Decoder& decoder) {
    std::vector<Message> messages;
    Message m;
    for (uint8_t b : bytes) {
        if (decoder.feed(b, m) == Decoder::complete) messages.push_back(m);
    }
    return messages;
}

bool same(const Message& a, const Message& b) {
    if (a.type != b.type || a.seq != b.seq || a.length != b.length) return false;
    for (uint8_t i = 0; i < a.length; ++i) {
        if (a.payload[i] != b.payload[i]) return false;
    }
    return true;
}

TEST(Protocol, TheConfigurationIsFiveLittleEndianFieldsInTheSpecsOrder) {
    Configuration wanted;
    wanted.hold_ms = 300;
    wanted.slow_blink_ms = 0x0102;
    wanted.fast_blink_ms = 7;
    wanted.heartbeat_timeout_ms = 0xFFFF;
    wanted.debounce_ms = 20;
    uint8_t payload[configuration_size] = {};
    encode_configuration(wanted, payload);
    const std::vector<uint8_t> bytes(payload, payload + configuration_size);
    EXPECT_EQ(bytes, (std::vector<uint8_t>{0x2C, 0x01, 0x02, 0x01, 7, 0, 0xFF, 0xFF, 20, 0}));
    const Configuration decoded = decode_configuration(payload);
    EXPECT_EQ(decoded.hold_ms, 300);
    EXPECT_EQ(decoded.slow_blink_ms, 0x0102);
    EXPECT_EQ(decoded.fast_blink_ms, 7);
    EXPECT_EQ(decoded.heartbeat_timeout_ms, 0xFFFF);
    EXPECT_EQ(decoded.debounce_ms, 20);
    EXPECT_LE(configuration_size, max_payload);
}

TEST(Protocol, Crc16IsCcittFalse) {
    const uint8_t check[] = {'1', '2', '3', '4', '5', '6', '7', '8', '9'};
    EXPECT_EQ(crc16(check, 9), 0x29B1);
    EXPECT_EQ(crc16(check, 0), 0xFFFF);
}

TEST(Protocol, AFrameHasNoZeroBeforeItsDelimiterAndRoundTrips) {
    // Zeros everywhere: in the seq, the payload, and as the whole payload.
    const Message m = make(type::save_result, 0, {0, 0, 7, 0});
    const auto frame = frame_of(m);
    ASSERT_FALSE(frame.empty());
    EXPECT_EQ(frame.front(), 0);
    EXPECT_EQ(frame.back(), 0);
    for (std::size_t i = 1; i + 1 < frame.size(); ++i) EXPECT_NE(frame[i], 0) << "byte " << i;
    EXPECT_LE(frame.size(), max_frame);
    Decoder decoder;
    const auto back = decode_all(frame, decoder);
    ASSERT_EQ(back.size(), 1u);
    EXPECT_TRUE(same(back[0], m));
}

TEST(Protocol, EveryLengthUpToTheMaximumRoundTripsAndLongerIsRefused) {
    std::mt19937 random(1);
    for (uint8_t length = 0; length <= max_payload; ++length) {
        std::vector<uint8_t> payload(length);
        for (auto& b : payload) b = static_cast<uint8_t>(random() % 3 == 0 ? 0 : random());
        const Message m = make(type::configure, static_cast<uint8_t>(random()), payload);
        Decoder decoder;
        const auto back = decode_all(frame_of(m), decoder);
        ASSERT_EQ(back.size(), 1u) << int(length);
        EXPECT_TRUE(same(back[0], m));
    }
    Message too_long;
    too_long.length = max_payload + 1;
    uint8_t out[max_frame];
    EXPECT_EQ(encode(too_long, out, sizeof out), 0);
    EXPECT_EQ(encode(make(type::reset, 1, {}), out, max_frame - 1), 0) << "a buffer shorter than max_frame";
}

TEST(Protocol, PartialReadsAndBackToBackFramesDecode) {
    std::vector<uint8_t> stream;
    std::vector<Message> sent;
    for (uint8_t i = 0; i < 50; ++i) {
        sent.push_back(make(static_cast<uint8_t>(type::start + i % 3), i, {i, static_cast<uint8_t>(i * 7)}));
        const auto frame = frame_of(sent.back());
        stream.insert(stream.end(), frame.begin(), frame.end());
    }
    Decoder decoder;
    std::vector<Message> received;
    Message m;
    for (std::size_t i = 0; i < stream.size(); i += 3) {  // as if read three bytes at a time
        for (std::size_t k = i; k < std::min(stream.size(), i + 3); ++k) {
            if (decoder.feed(stream[k], m) == Decoder::complete) received.push_back(m);
        }
    }
    ASSERT_EQ(received.size(), sent.size());
    for (std::size_t i = 0; i < sent.size(); ++i) EXPECT_TRUE(same(received[i], sent[i]));
    EXPECT_EQ(decoder.dropped(), 0u);
}

TEST(Protocol, NoiseAndCorruptionAreDroppedAndTheNextFrameStillArrives) {
    const Message first = make(type::save_request, 3, {}), second = make(type::state_report, 0, {1, 2, 3});
    auto corrupted = frame_of(first);
    corrupted[2] ^= 0x10;                           // a flipped bit
    std::vector<uint8_t> stream{0x55, 0xAA, 0x13};  // line noise before anything
    stream.insert(stream.end(), corrupted.begin(), corrupted.end());
    std::vector<uint8_t> garbage(100, 0x42);  // a long run without delimiter: overflow, then resync
    stream.insert(stream.end(), garbage.begin(), garbage.end());
    stream.push_back(0);
    const auto good = frame_of(second);
    stream.insert(stream.end(), good.begin(), good.end());
    Decoder decoder;
    const auto received = decode_all(stream, decoder);
    ASSERT_EQ(received.size(), 1u);
    EXPECT_TRUE(same(received[0], second));
    EXPECT_EQ(decoder.dropped(), 3u)
        << "the noise (ended by the frame's leading 0x00), the corrupted frame, the overlong run";
}

TEST(Protocol, RandomBitErrorsNeverDeliverAWrongMessage) {
    std::mt19937 random(7);
    int delivered_wrong = 0, delivered = 0;
    for (int trial = 0; trial < 20000; ++trial) {
        std::vector<uint8_t> payload(random() % (max_payload + 1));
        for (auto& b : payload) b = static_cast<uint8_t>(random());
        const Message m = make(static_cast<uint8_t>(random()), static_cast<uint8_t>(random()), payload);
        auto frame = frame_of(m);
        frame[random() % (frame.size() - 1)] ^= static_cast<uint8_t>(1u << (random() % 8));  // one flipped bit
        Decoder decoder;
        for (const Message& got : decode_all(frame, decoder)) {
            ++delivered;
            delivered_wrong += !same(got, m);
        }
    }
    EXPECT_EQ(delivered_wrong, 0) << "a single bit error is always caught by the CRC (or breaks the framing)";
    EXPECT_EQ(delivered, 0);
}

// The seeds were framed by scripts/make_protocol_corpus.py from the protocol document alone: the C++ decoder must
// read what an independent implementation writes.
TEST(Protocol, FramesFromTheIndependentPythonEncoderDecode) {
    const std::string corpus = GRASP_PROTOCOL_CORPUS_DIR;
    const std::vector<std::pair<int, std::vector<uint8_t>>> expected{{0, {type::hello}},
                                                                     {1, {type::hello_reply}},
                                                                     {2, {type::start}},
                                                                     {3, {type::reset}},
                                                                     {4, {type::save_result}},
                                                                     {6, {type::configure}},
                                                                     {8, {type::heartbeat, type::ack}},
                                                                     {10, {type::save_request}},
                                                                     {11, {type::cancel_request}},
                                                                     {12, {type::get_state}},
                                                                     {13, {type::cancel_result}}};
    for (const auto& [seed, types] : expected) {
        std::ifstream in(corpus + "/seed_" + std::to_string(seed), std::ios::binary);
        const std::vector<uint8_t> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
        Decoder decoder;
        const auto messages = decode_all(bytes, decoder);
        ASSERT_EQ(messages.size(), types.size()) << "seed " << seed;
        for (std::size_t i = 0; i < types.size(); ++i) EXPECT_EQ(messages[i].type, types[i]) << "seed " << seed;
    }
    std::ifstream in(corpus + "/seed_6", std::ios::binary);
    const std::vector<uint8_t> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    Decoder decoder;
    const auto configure = decode_all(bytes, decoder).at(0);
    EXPECT_EQ(configure.seq, 6);
    EXPECT_EQ(get_u16(configure.payload), 1000) << "hold duration, little-endian";
}

// The fuzz corpus replays here on every build, so the decoder's crash-free behaviour on it is a unit test too.
TEST(Protocol, TheFuzzCorpusDecodesWithoutFault) {
    const std::string corpus = GRASP_PROTOCOL_CORPUS_DIR;
    int files = 0;
    for (int i = 0; i < 64; ++i) {
        std::ifstream in(corpus + "/seed_" + std::to_string(i), std::ios::binary);
        if (!in) continue;
        ++files;
        const std::vector<uint8_t> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
        Decoder decoder;
        decode_all(bytes, decoder);
    }
    EXPECT_GE(files, 8);
}

}  // namespace
