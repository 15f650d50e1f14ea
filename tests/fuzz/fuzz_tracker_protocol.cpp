// One line from a stereo tracker (docs/protocol/stereo-tracker.md), as the plugin reads it: every line ends in a
// message or a ProtocolError, and every message decoded encodes to a line that decodes to the same message.
#include <grasp/tracker/tracker_protocol.hpp>

#include <cstdlib>
#include <string>

namespace {

using namespace grasp::tracker;

template <class Message, class Decode>
void round_trip(const nlohmann::json& parsed, Decode decode) {
    const Message message = decode(parsed);
    const std::string line = encode(message);
    if (line.find('\n') != std::string::npos) std::abort();  // one message, one line
    if (encode(decode(parse_line(line))) != line) std::abort();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    const std::string line(reinterpret_cast<const char*>(data), size);
    try {
        const nlohmann::json parsed = parse_line(line);
        const std::string type = type_of(parsed);
        if (type == "hello") round_trip<Hello>(parsed, decode_hello);
        if (type == "heartbeat") round_trip<Heartbeat>(parsed, decode_heartbeat);
        if (type == "pose_request") round_trip<PoseRequest>(parsed, decode_pose_request);
        if (type == "pose_reply") round_trip<PoseReply>(parsed, decode_pose_reply);
        if (type == "error") round_trip<ErrorReply>(parsed, decode_error);
    } catch (const ProtocolError&) {
    }
    return 0;
}
