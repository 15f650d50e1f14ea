// The hosts' command-line conventions CLI11 does not keep by itself: a usage error exits with 2 (CLI11's own codes
// are its internals: 105, 106, 114), and numeric options are checked here in place of CLI11's own: its
// NonNegativeNumber and PositiveNumber let a NaN through or explain a refusal with DBL_MAX in 309 digits, and its
// conversion of an unsigned option wraps "-1" to 2^64 - 1 and takes a count past the type's largest as the largest.
// Each check names the text it refuses.
#pragma once

#include <CLI/CLI.hpp>

#include <charconv>
#include <cmath>
#include <limits>
#include <optional>
#include <string>

namespace grasp::cli {

namespace detail {

inline bool finite_number(const std::string& text, double& value) {
    return CLI::detail::lexical_cast(text, value) && std::isfinite(value);
}

}  // namespace detail

// A finite number > 0.
inline CLI::Validator positive_number() {
    return CLI::Validator(
        [](std::string& text) {
            double value = 0.0;
            return detail::finite_number(text, value) && value > 0.0 ? std::string()
                                                                     : "'" + text + "' is not a positive number";
        },
        "POSITIVE");
}

// A finite number >= 0.
inline CLI::Validator non_negative_number() {
    return CLI::Validator(
        [](std::string& text) {
            double value = 0.0;
            return detail::finite_number(text, value) && value >= 0.0 ? std::string()
                                                                      : "'" + text + "' is not a non-negative number";
        },
        "NONNEGATIVE");
}

// Decimal digits only, read as an Integer without overflow, from `low` to `high`.
template <typename Integer>
CLI::Validator whole_number(Integer low, Integer high = std::numeric_limits<Integer>::max()) {
    static_assert(std::numeric_limits<Integer>::is_integer, "a whole number is an integer type");
    const std::string range = std::to_string(low) + " to " + std::to_string(high);
    const std::string shown = high == std::numeric_limits<Integer>::max()
                                  ? "INT >= " + std::to_string(low)
                                  : "INT in [" + std::to_string(low) + " .. " + std::to_string(high) + "]";
    return CLI::Validator(
        [low, high, range](std::string& text) {
            Integer value{};
            const char* end = text.data() + text.size();
            const bool digits = !text.empty() && text.find_first_not_of("0123456789") == std::string::npos;
            const auto [stop, error] = std::from_chars(text.data(), end, value);
            return digits && error == std::errc() && stop == end && value >= low && value <= high
                       ? std::string()
                       : "'" + text + "' is not a whole number from " + range;
        },
        shown);
}

// Parses the command line. Returns the code to exit with when the program should stop here: 0 after --help, 2 after
// a usage error (both printed); nothing when it should run.
inline std::optional<int> parse_command_line(CLI::App& app, int argc, char** argv) {
    try {
        app.parse(argc, argv);
        return std::nullopt;
    } catch (const CLI::ParseError& e) {
        const int help = app.exit(e);  // prints the help, or the error and a pointer to --help
        return e.get_exit_code() == 0 ? help : 2;
    }
}

}  // namespace grasp::cli
