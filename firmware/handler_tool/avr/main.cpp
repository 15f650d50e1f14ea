// The handler tool's firmware for the Arduino Nano (ATmega328P, 16 MHz), on bare avr-libc. The hardware layer is
// fixed at compile time (pins.hpp, inline register access; no virtual functions, nothing in SRAM but state): UART0
// at 115200 baud with a received-bytes ring filled by its interrupt, Timer0 at 1 kHz for the millisecond clock,
// buttons and outputs on the pins of pins.hpp. The logic is tool.cpp and the loop main_loop.hpp, the same code the
// host tests and the software twin run.
#include "../pins.hpp"
#include "../main_loop.hpp"

#include <avr/interrupt.h>
#include <avr/io.h>
#include <util/atomic.h>

namespace {

using handler_tool::pins::Pin;
using handler_tool::pins::Port;

// Pins are constants, so these fold into single sbi/cbi/sbic instructions.
inline volatile uint8_t& ddr(Port port) { return port == Port::b ? DDRB : DDRD; }
inline volatile uint8_t& out(Port port) { return port == Port::b ? PORTB : PORTD; }
inline volatile uint8_t& in(Port port) { return port == Port::b ? PINB : PIND; }

inline void make_output(Pin pin) { ddr(pin.port) |= static_cast<uint8_t>(1u << pin.bit); }
inline void make_input_pullup(Pin pin) {
    ddr(pin.port) &= static_cast<uint8_t>(~(1u << pin.bit));
    out(pin.port) |= static_cast<uint8_t>(1u << pin.bit);
}
inline void write(Pin pin, bool high) {
    if (high) {
        out(pin.port) |= static_cast<uint8_t>(1u << pin.bit);
    } else {
        out(pin.port) &= static_cast<uint8_t>(~(1u << pin.bit));
    }
}
inline bool pressed(Pin pin) { return (in(pin.port) & (1u << pin.bit)) == 0; }  // active low

volatile uint32_t milliseconds = 0;
constexpr uint8_t rx_size = 64;  // a power of two
volatile uint8_t rx_buffer[rx_size];
volatile uint8_t rx_head = 0, rx_tail = 0;

struct Nano {
    static uint32_t now() {
        uint32_t copy;
        ATOMIC_BLOCK(ATOMIC_RESTORESTATE) { copy = milliseconds; }
        return copy;
    }

    static bool read_byte(uint8_t& byte) {
        if (rx_head == rx_tail) return false;
        byte = rx_buffer[rx_tail];
        rx_tail = static_cast<uint8_t>((rx_tail + 1) & (rx_size - 1));
        return true;
    }

    static void write_byte(uint8_t byte) {
        while ((UCSR0A & (1 << UDRE0)) == 0) {
        }
        UDR0 = byte;
    }

    static bool grasp_pressed() { return pressed(handler_tool::pins::grasp_button); }
    static bool save_pressed() { return pressed(handler_tool::pins::save_button); }

    static void apply(const handler_tool::Outputs& o) {
        namespace pins = handler_tool::pins;
        // One port write for the three colours: pin by pin, an LED going from off to magenta would be red between
        // the two writes, and a camera (or a test) could catch it.
        static_assert(
            pins::led_red.port == Port::b && pins::led_green.port == Port::b && pins::led_blue.port == Port::b,
            "the LED's three pins share a port");
        constexpr uint8_t led_pins =
            (1u << pins::led_red.bit) | (1u << pins::led_green.bit) | (1u << pins::led_blue.bit);
        const uint8_t lit = static_cast<uint8_t>(((o.led & 1) != 0 ? 1u << pins::led_red.bit : 0u) |
                                                 ((o.led & 2) != 0 ? 1u << pins::led_green.bit : 0u) |
                                                 ((o.led & 4) != 0 ? 1u << pins::led_blue.bit : 0u));
        PORTB = static_cast<uint8_t>((PORTB & ~led_pins) | lit);  // no interrupt writes PORTB
        write(pins::two_finger_relay, o.two_finger_relay);
        write(pins::suction_relay, o.suction_relay);
    }
};

void setup() {
    // UART0: 115200 8N1, double speed (UBRR 16 at 16 MHz, as the Arduino core), receive interrupt.
    UCSR0A = 1 << U2X0;
    UBRR0H = 0;
    UBRR0L = 16;
    UCSR0B = (1 << RXEN0) | (1 << TXEN0) | (1 << RXCIE0);
    UCSR0C = (1 << UCSZ01) | (1 << UCSZ00);
    // Timer0: CTC, prescaler 64, 250 counts = 1 ms.
    TCCR0A = 1 << WGM01;
    TCCR0B = (1 << CS01) | (1 << CS00);
    OCR0A = 249;
    TIMSK0 = 1 << OCIE0A;
    namespace pins = handler_tool::pins;
    make_input_pullup(pins::grasp_button);
    make_input_pullup(pins::save_button);
    const Pin outputs[] = {pins::two_finger_relay, pins::suction_relay, pins::led_red, pins::led_green, pins::led_blue};
    for (const Pin& pin : outputs) {
        make_output(pin);
        write(pin, false);
    }
    sei();
}

}  // namespace

ISR(TIMER0_COMPA_vect) { milliseconds = milliseconds + 1; }

ISR(USART_RX_vect) {
    const uint8_t byte = UDR0;
    const uint8_t next = static_cast<uint8_t>((rx_head + 1) & (rx_size - 1));
    if (next != rx_tail) {  // full: the byte is lost, and the frame with it (the host retries)
        rx_buffer[rx_head] = byte;
        rx_head = next;
    }
}

int main() {
    setup();
    // Static, so its size shows in the .bss that avr-size reports and the build checks against the RAM budget.
    static handler_tool::MainLoop<Nano> loop;
    for (;;) loop.step();
}
