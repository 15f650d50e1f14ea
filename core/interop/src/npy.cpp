#include "npy.hpp"

#include <grasp/util/file_text.hpp>
#include <grasp/util/diagnostic.hpp>

#include <algorithm>
#include <bit>
#include <charconv>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <limits>

namespace grasp::interop {

namespace {

static_assert(std::endian::native == std::endian::little, "the .npy reader and writer assume a little-endian host");

constexpr char magic[] = "\x93NUMPY";
constexpr std::size_t magic_size = 6;

[[noreturn]] void refuse(const std::filesystem::path& file, const std::string& message) {
    throw InputError({{Severity::error, {file, 0, 0}, "", message}});
}

// The value of 'key' in the header's Python dict literal, as written (up to the next top-level comma).
std::string header_value(const std::string& header, const std::string& key, const std::filesystem::path& file) {
    const std::size_t at = header.find("'" + key + "'");
    if (at == std::string::npos) refuse(file, "the .npy header has no '" + key + "'");
    std::size_t start = header.find(':', at);
    if (start == std::string::npos) refuse(file, "the .npy header's '" + key + "' has no value");
    ++start;
    while (start < header.size() && header[start] == ' ') ++start;
    std::size_t end = start;
    int depth = 0;
    for (; end < header.size(); ++end) {
        const char c = header[end];
        if (c == '(') ++depth;
        if (c == ')') --depth;
        if ((c == ',' || c == '}') && depth == 0) break;
    }
    return header.substr(start, end - start);
}

std::vector<std::size_t> shape_of(const std::string& text, const std::filesystem::path& file) {
    if (text.size() < 2 || text.front() != '(' || text.back() != ')') refuse(file, "the .npy shape is not a tuple");
    std::vector<std::size_t> shape;
    std::string digits;
    for (std::size_t i = 1; i < text.size(); ++i) {
        const char c = text[i];
        if (c >= '0' && c <= '9') {
            digits += c;
        } else if (c == ',' || c == ')') {
            if (!digits.empty()) {
                std::size_t size = 0;
                const auto [end, error] = std::from_chars(digits.data(), digits.data() + digits.size(), size);
                if (error != std::errc() || end != digits.data() + digits.size()) {
                    refuse(file, "the .npy shape " + text + " has a dimension beyond " +
                                     std::to_string(std::numeric_limits<std::size_t>::max()));
                }
                shape.push_back(size);
            }
            digits.clear();
        } else if (c != ' ' && c != 'L') {
            refuse(file, "the .npy shape " + text + " is not a tuple of whole numbers");
        }
    }
    return shape;
}

}  // namespace

NpyHeader read_npy_header(const std::filesystem::path& file) {
    const std::uintmax_t size = regular_file_size(file);
    std::ifstream in(file, std::ios::binary);
    // The largest header a writer makes is well under this; NumPy itself refuses headers beyond 10^4 bytes to read.
    std::string bytes(std::min<std::uintmax_t>(size, 1 << 16), '\0');
    in.read(bytes.data(), static_cast<std::streamsize>(bytes.size()));
    if (!in) refuse(file, "cannot read the file's header");
    if (bytes.size() < magic_size + 4 || bytes.compare(0, magic_size, magic, magic_size) != 0) {
        refuse(file, "not a NumPy .npy file (it does not start with \\x93NUMPY)");
    }
    const unsigned major = static_cast<unsigned char>(bytes[6]);
    std::size_t header_size = 0;
    std::size_t header_start = 0;
    if (major == 1) {
        header_size =
            static_cast<unsigned char>(bytes[8]) | static_cast<std::size_t>(static_cast<unsigned char>(bytes[9])) << 8;
        header_start = 10;
    } else if (major == 2 || major == 3) {
        if (bytes.size() < 12) refuse(file, "the .npy header is cut short");
        for (int i = 0; i < 4; ++i)
            header_size |= static_cast<std::size_t>(static_cast<unsigned char>(bytes[8 + i])) << (8 * i);
        header_start = 12;
    } else {
        refuse(file, ".npy format version " + std::to_string(major) + " is not one this reader knows (1, 2 or 3)");
    }
    if (header_start + header_size > bytes.size()) refuse(file, "the .npy header is cut short or too long");
    const std::string header = bytes.substr(header_start, header_size);
    const std::string descr = header_value(header, "descr", file);
    NpyHeader out;
    out.float32 = descr == "'<f4'";
    if (!out.float32 && descr != "'<f8'") {
        refuse(file, "the array holds " + descr + "; grasp arrays are little-endian floats ('<f4' or '<f8')");
    }
    const std::string order = header_value(header, "fortran_order", file);
    if (order != "False" && order != "True") refuse(file, "the .npy fortran_order is " + order);
    out.fortran_order = order == "True";
    const std::vector<std::size_t> shape = shape_of(header_value(header, "shape", file), file);
    if (shape.size() != 2) refuse(file, "the array has " + std::to_string(shape.size()) + " dimensions, not 2");
    out.rows = shape[0];
    out.columns = shape[1];
    out.data_start = header_start + header_size;
    const std::size_t width = out.float32 ? 4 : 8;
    const std::uintmax_t data_size = size - out.data_start;
    const std::string array = std::to_string(out.rows) + " x " + std::to_string(out.columns) + " array";
    if (out.columns != 0 && out.rows > data_size / width / out.columns) {
        refuse(file, "the file is shorter than its " + array);
    }
    if (data_size != out.rows * out.columns * width) refuse(file, "the file is longer than its " + array);
    return out;
}

Matrix read_npy_values(const std::filesystem::path& file, const NpyHeader& header) {
    Matrix matrix;
    matrix.rows = header.rows;
    matrix.columns = header.columns;
    matrix.from_float32 = header.float32;
    matrix.values.resize(matrix.rows * matrix.columns);
    const std::size_t width = header.float32 ? 4 : 8;
    std::ifstream in(file, std::ios::binary);
    in.seekg(static_cast<std::streamoff>(header.data_start));
    std::vector<char> block(std::size_t{1} << 20);
    for (std::size_t first = 0; first < matrix.values.size();) {
        const std::size_t count = std::min(block.size() / width, matrix.values.size() - first);
        if (!in.read(block.data(), static_cast<std::streamsize>(count * width))) {
            refuse(file, "the file ended while its values were read (did it shrink?)");
        }
        for (std::size_t k = 0; k < count; ++k) {
            const std::size_t i = first + k;
            // Fortran order stores column after column.
            const std::size_t row = header.fortran_order ? i % matrix.rows : i / matrix.columns;
            const std::size_t column = header.fortran_order ? i / matrix.rows : i % matrix.columns;
            const char* at = block.data() + k * width;
            double value = 0.0;
            if (header.float32) {
                float single = 0.0f;
                std::memcpy(&single, at, 4);
                value = single;
            } else {
                std::memcpy(&value, at, 8);
            }
            matrix.values[row * matrix.columns + column] = value;
        }
        first += count;
    }
    return matrix;
}

std::string npy_bytes(const Matrix& matrix) {
    std::string header = "{'descr': '<f8', 'fortran_order': False, 'shape': (" + std::to_string(matrix.rows) + ", " +
                         std::to_string(matrix.columns) + "), }";
    // NumPy pads the header with spaces and a newline so that the data starts on a multiple of 64 bytes.
    const std::size_t unpadded = magic_size + 4 + header.size() + 1;
    header.append((64 - unpadded % 64) % 64, ' ');
    header += '\n';
    std::string out(magic, magic_size);
    out += '\x01';
    out += '\x00';
    out += static_cast<char>(header.size() & 0xff);
    out += static_cast<char>(header.size() >> 8);
    out += header;
    const std::size_t data_start = out.size();
    out.resize(data_start + matrix.values.size() * 8);
    std::memcpy(out.data() + data_start, matrix.values.data(), matrix.values.size() * 8);
    return out;
}

}  // namespace grasp::interop
