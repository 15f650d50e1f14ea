// One pass of the handler tool's main loop, over a board fixed at compile time: the firmware runs it on the Nano's
// registers (avr/main.cpp) and the software twin on a pty and the wall clock (twin/), so both answer alike.
//
// A Board provides static functions: uint32_t now() (ms), bool read_byte(uint8_t&), void write_byte(uint8_t),
// bool grasp_pressed(), bool save_pressed(), void apply(const Outputs&).
#ifndef GRASP_HANDLER_TOOL_MAIN_LOOP_HPP
#define GRASP_HANDLER_TOOL_MAIN_LOOP_HPP

#include "tool.hpp"

namespace handler_tool {

template <typename Board>
class MainLoop {
public:
    void step() {
        const uint32_t t = Board::now();
        uint8_t byte;
        while (Board::read_byte(byte)) {
            if (decoder_.feed(byte, message_) == handler_protocol::Decoder::complete) tool_.receive(message_, t);
        }
        if (t != last_tick_) {  // buttons are sampled once a millisecond
            last_tick_ = t;
            tool_.tick(t, Board::grasp_pressed(), Board::save_pressed());
        }
        while (tool_.next_outgoing(message_, t)) {
            const uint16_t length = handler_protocol::encode(message_, frame_, sizeof frame_);
            for (uint16_t i = 0; i < length; ++i) Board::write_byte(frame_[i]);
        }
        Board::apply(tool_.outputs(t));
    }

    const Tool& tool() const { return tool_; }

private:
    Tool tool_;
    handler_protocol::Decoder decoder_;
    handler_protocol::Message message_;
    uint8_t frame_[handler_protocol::max_frame] = {};
    uint32_t last_tick_ = 0;
};

}  // namespace handler_tool

#endif
