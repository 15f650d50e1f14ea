// The strict reader every configuration file kind shares (evaluations, trial logs, synthesis jobs, ...): a mapping
// read key by key, every key read ticked off, what is left over refused, every refusal naming the file, the line and
// the key's path, and one wording per kind of error. Relative paths resolve beside the file, then among the shipped
// configs, for every file kind alike.
#pragma once

#include <grasp/util/diagnostic.hpp>

#include <yaml-cpp/yaml.h>

#include <filesystem>
#include <limits>
#include <string>
#include <utility>
#include <vector>

namespace grasp::config {

class Section {
public:
    // `prefix` is the key path above this mapping ("object/"). The file and the diagnostics outlive the section.
    Section(const YAML::Node& node, std::string prefix, const std::filesystem::path& file,
            std::vector<Diagnostic>& diagnostics);

    bool valid() const { return node_ && node_.IsMap(); }

    // The value of `key` (a null node when absent), ticked off as read.
    YAML::Node take(const std::string& key);

    // Refuses a key that is absent or null ("required key is missing"); false then. A section that is not there says
    // nothing: whoever required it has said so.
    bool require(const std::string& key);

    // Refuses the keys nobody took ("unknown key (known keys: ...)", as a plugin's schema words it), and keys that are
    // no names (`? [a, b]: c`); `known` lists the keys for the message.
    void finish(const std::string& known);

    // `range` words the bounds with their unit for the message ("from 0.01 to 600 s"); `why` follows it.
    double number(const std::string& key, double fallback, double low, double high, const std::string& range,
                  const std::string& why = "");
    long long integer(const std::string& key, long long fallback, long long low,
                      long long high = std::numeric_limits<long long>::max(), const std::string& why = "");
    // A number, or [low, high] with low <= high, each in [minimum, maximum].
    std::pair<double, double> range(const std::string& key, std::pair<double, double> fallback, double minimum,
                                    double maximum, const std::string& what);
    // true or false (True, False too, as ROS launch files write them).
    bool flag(const std::string& key, bool fallback);
    // Text; a mapping or list is refused.
    std::string text(const std::string& key, const std::string& fallback = "");
    // An existing file, beside this file or among the shipped configs; empty (and an error) when it is not there.
    std::filesystem::path path(const std::string& key, bool required);
    std::filesystem::path existing(const YAML::Node& at, const std::string& key, const std::string& text);
    // The items of the list at `key`, each with its key path ("key/3"); none when the key is absent or null. Anything
    // but a list is refused: "expected a list of <what>".
    std::vector<std::pair<std::string, YAML::Node>> items(const std::string& key, const std::string& what);
    // A list of finite numbers (none when absent).
    std::vector<double> numbers(const std::string& key);
    // A list of existing files, each as path() finds one (none when absent).
    std::vector<std::filesystem::path> files(const std::string& key, const std::string& what);
    // The entries of a mapping whose keys the user names (type numbers, format names, cascades): each key's name and
    // value, every one taken; a key that is no name is refused as finish() refuses it.
    std::vector<std::pair<std::string, YAML::Node>> entries();
    // A nested mapping, or an error when the key holds something else.
    Section section(const std::string& key);
    // A mapping found under this one by other means (an item of a list), its keys under `key`.
    Section nested(const YAML::Node& node, const std::string& key) const;

    void error(const YAML::Node& at, const std::string& key, const std::string& message);

    const YAML::Node& node() const { return node_; }
    const std::filesystem::path& file() const { return file_; }
    std::vector<Diagnostic>& diagnostics() { return diagnostics_; }

private:
    YAML::Node node_;
    std::string prefix_;
    const std::filesystem::path& file_;
    std::vector<Diagnostic>& diagnostics_;
    std::vector<std::string> taken_;
};

// Throws the errors, if any, sorted into the file's order.
void throw_in_file_order(std::vector<Diagnostic>& diagnostics);

}  // namespace grasp::config
