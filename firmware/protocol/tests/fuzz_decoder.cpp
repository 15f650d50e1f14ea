// libFuzzer target (scripts/fuzz.sh): any byte stream through the decoder; every message it accepts must encode
// again to a frame that decodes to the same message.
#include "handler_protocol.hpp"

#include <cstddef>
#include <cstdlib>

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    using namespace handler_protocol;
    Decoder decoder;
    Message message;
    for (size_t i = 0; i < size; ++i) {
        if (decoder.feed(data[i], message) != Decoder::complete) continue;
        uint8_t frame[max_frame];
        const uint16_t length = encode(message, frame, sizeof frame);
        if (length == 0 || length > max_frame) std::abort();
        Decoder again;
        Message copy;
        Decoder::Status status = Decoder::incomplete;
        for (uint16_t k = 0; k < length; ++k) status = again.feed(frame[k], copy);
        if (status != Decoder::complete || copy.type != message.type || copy.seq != message.seq ||
            copy.length != message.length)
            std::abort();
        for (uint8_t k = 0; k < message.length; ++k) {
            if (copy.payload[k] != message.payload[k]) std::abort();
        }
    }
    return 0;
}
