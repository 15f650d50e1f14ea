#include "handler_protocol.hpp"

namespace handler_protocol {

uint16_t crc16(const uint8_t* data, uint16_t length) {
    uint16_t crc = 0xFFFF;
    for (uint16_t i = 0; i < length; ++i) {
        crc = static_cast<uint16_t>(crc ^ (static_cast<uint16_t>(data[i]) << 8));
        for (uint8_t bit = 0; bit < 8; ++bit) {
            crc = (crc & 0x8000) ? static_cast<uint16_t>((crc << 1) ^ 0x1021) : static_cast<uint16_t>(crc << 1);
        }
    }
    return crc;
}

uint16_t encode(const Message& message, uint8_t* out, uint16_t capacity) {
    if (message.length > max_payload || capacity < max_frame) return 0;
    uint8_t body[max_body];
    uint8_t size = 0;
    body[size++] = message.type;
    body[size++] = message.seq;
    body[size++] = message.length;
    for (uint8_t i = 0; i < message.length; ++i) body[size++] = message.payload[i];
    const uint16_t crc = crc16(body, size);
    body[size++] = static_cast<uint8_t>(crc >> 8);
    body[size++] = static_cast<uint8_t>(crc & 0xFF);
    // COBS: each run of non-zero bytes is preceded by its length + 1; zeros disappear. Bodies are < 254 bytes, so
    // there is never a 0xFF block.
    uint16_t written = 0;
    out[written++] = 0x00;
    uint16_t code_at = written++;
    uint8_t code = 1;
    for (uint8_t i = 0; i < size; ++i) {
        if (body[i] == 0) {
            out[code_at] = code;
            code_at = written++;
            code = 1;
        } else {
            out[written++] = body[i];
            ++code;
        }
    }
    out[code_at] = code;
    out[written++] = 0x00;
    return written;
}

Decoder::Status Decoder::feed(uint8_t byte, Message& out) {
    if (byte != 0x00) {
        if (size_ < max_frame - 2) {  // the two delimiters are not stored
            buffer_[size_++] = byte;
        } else {
            overflow_ = true;  // keep reading up to the delimiter, then drop
        }
        return incomplete;
    }
    if (size_ == 0 && !overflow_) return incomplete;  // delimiters back to back (resynchronisation) are fine
    const Status status = overflow_ ? bad_frame : finish(out);
    size_ = 0;
    overflow_ = false;
    if (status != complete) ++dropped_;
    return status;
}

Decoder::Status Decoder::finish(Message& out) {
    uint8_t body[max_frame];
    uint8_t size = 0;
    uint8_t i = 0;
    while (i < size_) {
        const uint8_t code = buffer_[i++];
        if (code == 0) return bad_frame;
        for (uint8_t k = 1; k < code; ++k) {
            if (i >= size_) return bad_frame;
            body[size++] = buffer_[i++];
        }
        if (i < size_) body[size++] = 0;  // the zero the code stood for (none after the last block)
    }
    if (size < body_overhead) return bad_frame;
    const uint16_t crc = static_cast<uint16_t>((body[size - 2] << 8) | body[size - 1]);
    if (crc16(body, static_cast<uint16_t>(size - 2)) != crc) return bad_checksum;
    const uint8_t length = body[2];
    if (length > max_payload || length != size - body_overhead) return bad_length;
    out.type = body[0];
    out.seq = body[1];
    out.length = length;
    for (uint8_t k = 0; k < length; ++k) out.payload[k] = body[3 + k];
    return complete;
}

}  // namespace handler_protocol
