// The fixture of the tests of a strict file reader (config::Section's users: evaluations, trial logs, synthesis
// jobs): one file in a temporary folder, written from text, and what the reader says of it.
#pragma once

#include <grasp/util/diagnostic.hpp>

#include "plugin_harness.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <functional>
#include <string>

class StrictFileTest : public ::testing::Test {
protected:
    // `read` is the reader under test; `name` the file's name in the folder.
    StrictFileTest(std::string name, std::function<void(const std::filesystem::path&)> read) :
        name_(std::move(name)), read_(std::move(read)) {}

    std::filesystem::path write(const std::string& text) {
        const std::filesystem::path file = folder.path() / name_;
        std::ofstream(file) << text;
        return file;
    }

    // Every diagnostic's text, one a line, or "accepted".
    std::string refusal(const std::string& text) {
        try {
            read_(write(text));
        } catch (const grasp::InputError& e) {
            std::string all;
            for (const auto& d : e.diagnostics()) all += d.to_string() + "\n";
            return all;
        }
        return "accepted";
    }

    grasp::harness::TemporaryFolder folder;

private:
    std::string name_;
    std::function<void(const std::filesystem::path&)> read_;
};
