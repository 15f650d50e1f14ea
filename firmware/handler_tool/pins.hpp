// The Arduino Nano's pins used by the handler tool (ATmega328P ports). The same map is in README.md.
#ifndef GRASP_HANDLER_TOOL_PINS_HPP
#define GRASP_HANDLER_TOOL_PINS_HPP

#include <stdint.h>

namespace handler_tool {
namespace pins {

enum class Port : uint8_t { b, d };

struct Pin {
    Port port;
    uint8_t bit;
};

constexpr Pin grasp_button{Port::d, 2};      // D2, to ground, internal pull-up (active low)
constexpr Pin save_button{Port::d, 3};       // D3, to ground, internal pull-up (active low)
constexpr Pin two_finger_relay{Port::d, 7};  // D7, relay driver input (active high)
constexpr Pin suction_relay{Port::b, 0};     // D8, relay driver input (active high)
constexpr Pin led_red{Port::b, 1};           // D9, common-cathode RGB LED through 220 Ω
constexpr Pin led_green{Port::b, 2};         // D10
constexpr Pin led_blue{Port::b, 3};          // D11

}  // namespace pins
}  // namespace handler_tool

#endif
