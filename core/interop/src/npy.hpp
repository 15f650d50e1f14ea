// NumPy's .npy files of one 2-D array of little-endian floats, as graspnetAPI saves its grasp arrays: read from
// float32 or float64 in either order, written as float64 in C order (lossless for the doubles of a dataset).
#pragma once

#include <cstddef>
#include <filesystem>
#include <string>
#include <vector>

namespace grasp::interop {

struct Matrix {
    std::size_t rows = 0;
    std::size_t columns = 0;
    std::vector<double> values;  // row-major
    bool from_float32 = false;
    double at(std::size_t row, std::size_t column) const { return values[row * columns + column]; }
};

// What a .npy file's header declares, checked against the file's size.
struct NpyHeader {
    std::size_t rows = 0;
    std::size_t columns = 0;
    bool float32 = false;
    bool fortran_order = false;
    std::size_t data_start = 0;
};

// Both throw InputError naming the file and what is wrong with its header or size. The header is read alone, so a
// caller can refuse a shape before the values are read; the values are read in blocks, never the whole file at once.
NpyHeader read_npy_header(const std::filesystem::path& file);
Matrix read_npy_values(const std::filesystem::path& file, const NpyHeader& header);
std::string npy_bytes(const Matrix& matrix);

}  // namespace grasp::interop
