// handler-tool-sim: runs the real firmware ELF in simavr (ATmega328P, 16 MHz) with UART0 on a pty, so a host talks
// to it exactly as to a Nano on USB serial, and a test drives the buttons and records the LED and relay pins in
// simulated time (README.md in this folder).
//
// The UART bridge is our own and runs on the simulation thread: simavr's stock uart_pty part hands bytes to a helper
// thread through a small FIFO and drops them when that thread is descheduled (../../docs/decisions/0010).
#include "stand_in_console.hpp"

extern "C" {
#include <avr_ioport.h>
#include <avr_uart.h>
#include <sim_avr.h>
#include <sim_elf.h>
#include <sim_io.h>
#include <sim_irq.h>
}

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <deque>
#include <list>
#include <string>
#include <thread>

namespace {

using namespace handler_tool;
using Clock = std::chrono::steady_clock;

struct Options {
    std::string firmware;
    bool wait_go = false, realtime = false;
    double max_sim_s = 0;
};

bool parse(int argc, char** argv, Options& o) {
    for (int i = 1; i < argc; ++i) {
        const std::string a = argv[i];
        if (a == "--wait-go") {
            o.wait_go = true;
        } else if (a == "--realtime") {
            o.realtime = true;
        } else if (a == "--max-sim-s" && i + 1 < argc) {
            o.max_sim_s = std::atof(argv[++i]);
        } else if (!a.empty() && a[0] != '-' && o.firmware.empty()) {
            o.firmware = a;
        } else {
            return false;
        }
    }
    return !o.firmware.empty();
}

struct Bridge {
    std::deque<uint8_t> to_host, to_avr;
    bool avr_can_take = true;  // the UART's receive FIFO has room (XON), or is full (XOFF)
    bool line_reported = false;
};

struct Watched {
    pins::Pin pin;
    bool level;
};

struct Pulse {
    avr_t* avr;
    pins::Pin pin;
    bool restore;
};

std::list<Pulse> pulses;  // alive until their cycle timer fires

avr_irq_t* pin_irq(avr_t* avr, pins::Pin pin) {
    return avr_io_getirq(avr, AVR_IOCTL_IOPORT_GETIRQ(pin.port == pins::Port::b ? 'B' : 'D'), pin.bit);
}

uint64_t sim_us(const avr_t* avr) { return avr->cycle * 1000000ull / avr->frequency; }

avr_t* watched_avr = nullptr;

// A pty ignores the baud rate, so a wrong UBRR would pass every scenario: the line settings the firmware programmed
// are read from its registers when it first sends, and reported for the tests to check.
void report_line_settings(const avr_t* avr) {
    constexpr uint16_t ucsr0a = 0xC0, ucsr0c = 0xC2, ubrr0l = 0xC4, ubrr0h = 0xC5;  // ATmega328P data addresses
    const unsigned ubrr = avr->data[ubrr0l] | ((avr->data[ubrr0h] & 0x0F) << 8);
    const unsigned divisor = (avr->data[ucsr0a] & 0x02) != 0 ? 8 : 16;  // U2X0 doubles the speed
    const unsigned bits = 5 + ((avr->data[ucsr0c] >> 1) & 0x03);
    stand_in::report_uart(static_cast<unsigned>(avr->frequency / (divisor * (ubrr + 1))), bits);
}

void on_uart_output(avr_irq_t*, uint32_t value, void* param) {
    auto* bridge = static_cast<Bridge*>(param);
    if (!bridge->line_reported) {
        bridge->line_reported = true;
        report_line_settings(watched_avr);
    }
    bridge->to_host.push_back(static_cast<uint8_t>(value));
}
void on_xon(avr_irq_t*, uint32_t, void* param) { static_cast<Bridge*>(param)->avr_can_take = true; }
void on_xoff(avr_irq_t*, uint32_t, void* param) { static_cast<Bridge*>(param)->avr_can_take = false; }

// The pins one instruction changed (a port write sets several at once), reported together after it.
std::vector<stand_in::PinLevel> changed_pins;

void on_pin(avr_irq_t*, uint32_t value, void* param) {
    auto* w = static_cast<Watched*>(param);
    const bool level = value != 0;
    if (level == w->level) return;  // the firmware rewrites its outputs on every pass; only changes are news
    w->level = level;
    changed_pins.push_back({w->pin, level});
}

// A button drives its pin from outside, as the real switch to ground does. Raising the pin's IRQ alone is not enough:
// simavr re-applies the internal pull-up to every input pin whenever the firmware writes the port, so the level is
// also set as the port's external value, which simavr then uses instead.
void drive_input(avr_t* avr, pins::Pin pin, bool level) {
    static uint8_t mask[2] = {}, value[2] = {};
    const int port = pin.port == pins::Port::b ? 0 : 1;
    mask[port] = static_cast<uint8_t>(mask[port] | (1u << pin.bit));
    value[port] = static_cast<uint8_t>(level ? value[port] | (1u << pin.bit) : value[port] & ~(1u << pin.bit));
    avr_ioport_external_t external;
    external.name = port == 0 ? 'B' : 'D';
    external.mask = mask[port];
    external.value = value[port];
    avr_ioctl(avr, AVR_IOCTL_IOPORT_SET_EXTERNAL(port == 0 ? 'B' : 'D'), &external);
    avr_raise_irq(pin_irq(avr, pin), level ? 1 : 0);
}

avr_cycle_count_t end_pulse(avr_t* avr, avr_cycle_count_t, void* param) {
    auto* p = static_cast<Pulse*>(param);
    drive_input(avr, p->pin, p->restore);
    stand_in::report_pulse_end(p->pin, sim_us(avr));
    pulses.remove_if([p](const Pulse& q) { return &q == p; });
    return 0;
}

// The console's commands on the simulated chip: buttons drive pins, a pulse ends on a cycle timer.
class SimConsoleBoard final : public stand_in::Board {
public:
    SimConsoleBoard(avr_t* avr, bool running) : avr_(avr), running_(running) {}
    bool running() const { return running_; }

    void go() override { running_ = true; }
    void drive(pins::Pin pin, bool level) override { drive_input(avr_, pin, level); }
    void pulse(pins::Pin pin, bool level, uint32_t ms) override {
        drive(pin, level);
        pulses.push_back({avr_, pin, !level});
        avr_cycle_timer_register_usec(avr_, ms * 1000, end_pulse, &pulses.back());
    }
    uint64_t now_us() const override { return sim_us(avr_); }

private:
    avr_t* avr_;
    bool running_;
};

// simavr 1.6 has no function to free what elf_read_firmware allocated; the simulator may refer to it until the end.
void free_firmware(elf_firmware_t& firmware) {
    std::free(firmware.flash);
    std::free(firmware.eeprom);
    std::free(firmware.fuse);
    std::free(firmware.lockbits);
    for (uint32_t i = 0; i < firmware.symbolcount; ++i) std::free(firmware.symbol[i]);
    std::free(firmware.symbol);
}

}  // namespace

int main(int argc, char** argv) {
    std::setvbuf(stdout, nullptr, _IOLBF, 0);
    Options options;
    if (!parse(argc, argv, options)) {
        std::fprintf(stderr, "usage: handler-tool-sim [--wait-go] [--realtime] [--max-sim-s S] FIRMWARE.elf\n");
        return 2;
    }
    elf_firmware_t firmware;
    std::memset(&firmware, 0, sizeof firmware);
    if (elf_read_firmware(options.firmware.c_str(), &firmware) != 0) {
        std::fprintf(stderr, "handler-tool-sim: cannot read the firmware %s\n", options.firmware.c_str());
        return 2;
    }
    if (firmware.mmcu[0] == '\0') {  // our ELF has no .mmcu section: the Nano's chip and clock
        std::strcpy(firmware.mmcu, "atmega328p");
        firmware.frequency = 16000000;
    }
    avr_t* avr = avr_make_mcu_by_name(firmware.mmcu);
    if (avr == nullptr) {
        std::fprintf(stderr, "handler-tool-sim: simavr does not know the chip %s\n", firmware.mmcu);
        return 2;
    }
    avr_init(avr);
    avr->log = LOG_ERROR;
    avr_load_firmware(avr, &firmware);
    watched_avr = avr;

    Bridge bridge;
    uint32_t flags = 0;
    avr_ioctl(avr, AVR_IOCTL_UART_GET_FLAGS('0'), &flags);
    flags &= ~AVR_UART_FLAG_STDIO;  // bytes go to the pty, not to simavr's console
    avr_ioctl(avr, AVR_IOCTL_UART_SET_FLAGS('0'), &flags);
    avr_irq_t* uart_in = avr_io_getirq(avr, AVR_IOCTL_UART_GETIRQ('0'), UART_IRQ_INPUT);
    avr_irq_register_notify(avr_io_getirq(avr, AVR_IOCTL_UART_GETIRQ('0'), UART_IRQ_OUTPUT), on_uart_output, &bridge);
    avr_irq_register_notify(avr_io_getirq(avr, AVR_IOCTL_UART_GETIRQ('0'), UART_IRQ_OUT_XON), on_xon, &bridge);
    avr_irq_register_notify(avr_io_getirq(avr, AVR_IOCTL_UART_GETIRQ('0'), UART_IRQ_OUT_XOFF), on_xoff, &bridge);

    for (const pins::Pin& button : stand_in::inputs) drive_input(avr, button, true);  // released
    std::list<Watched> watched;
    for (const pins::Pin& pin : stand_in::outputs) {
        watched.push_back({pin, false});
        avr_irq_register_notify(pin_irq(avr, pin), on_pin, &watched.back());
    }

    stand_in::Console console;
    SimConsoleBoard board(avr, !options.wait_go);
    const auto wall_start = Clock::now();
    bool quit = false;
    while (!board.running() && !quit) {
        quit = !console.serve(board);
        std::this_thread::sleep_for(std::chrono::milliseconds(1));
    }
    const auto wall_go = Clock::now();
    std::string reason = quit ? "quit" : "";
    for (uint64_t iteration = 0; !quit; ++iteration) {
        const int state = avr_run(avr);
        if (!changed_pins.empty()) {
            stand_in::report_outputs(changed_pins, sim_us(avr));
            changed_pins.clear();
        }
        if (state == cpu_Done || state == cpu_Crashed) {
            reason = state == cpu_Done ? "done" : "crashed";
            break;
        }
        if (iteration % 1024 != 0) continue;
        console.pty().read_from_host(bridge.to_avr);
        while (bridge.avr_can_take && !bridge.to_avr.empty()) {
            avr_raise_irq(uart_in, bridge.to_avr.front());
            bridge.to_avr.pop_front();
        }
        console.pty().write_to_host(bridge.to_host);
        quit = !console.serve(board);
        if (quit) reason = "quit";
        const uint64_t now_us = sim_us(avr);
        if (options.max_sim_s > 0 && now_us >= options.max_sim_s * 1e6) {
            reason = "max-sim-time";
            break;
        }
        if (options.realtime) {  // pace simulated time to the wall clock
            const auto ahead = std::chrono::microseconds(now_us) - (Clock::now() - wall_go);
            if (ahead > std::chrono::microseconds(500)) std::this_thread::sleep_for(ahead);
        }
    }
    console.pty().write_to_host(bridge.to_host);
    const double wall_s = std::chrono::duration<double>(Clock::now() - wall_start).count();
    stand_in::report_exit(reason, static_cast<double>(sim_us(avr)) / 1e6, wall_s);
    avr_terminate(avr);
    free_firmware(firmware);
    return reason == "crashed" ? 1 : 0;
}
