#pragma once
// Helpers shared by the test suites: temporary folders, running the msph executable, reading
// numbers back from summary.json.
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <sstream>
#include <stdexcept>
#include <string>
#include <sys/wait.h>

#include <hdf5.h>
#include <vector>

namespace msph::test {

// Dimensions of dataset `name` in HDF5 file `file`; empty if it does not exist.
std::vector<hsize_t> dataset_dims(const std::string& file, const std::string& name) {
  std::vector<hsize_t> d;
  hid_t f = H5Fopen(file.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  if (f < 0) return d;
  if (H5Lexists(f, name.c_str(), H5P_DEFAULT) > 0) {
    hid_t ds = H5Dopen2(f, name.c_str(), H5P_DEFAULT);
    hid_t sp = H5Dget_space(ds);
    const int rank = H5Sget_simple_extent_ndims(sp);
    d.resize(rank);
    H5Sget_simple_extent_dims(sp, d.data(), nullptr);
    H5Sclose(sp);
    H5Dclose(ds);
  }
  H5Fclose(f);
  return d;
}

// A double dataset of an HDF5 file, flattened (empty if absent).
inline std::vector<double> read_dataset(const std::string& file, const std::string& name) {
  std::vector<double> out;
  hid_t f = H5Fopen(file.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  if (f < 0) return out;
  if (H5Lexists(f, name.c_str(), H5P_DEFAULT) > 0) {
    hid_t ds = H5Dopen2(f, name.c_str(), H5P_DEFAULT);
    hid_t sp = H5Dget_space(ds);
    out.resize(static_cast<std::size_t>(H5Sget_simple_extent_npoints(sp)));
    H5Dread(ds, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, out.data());
    H5Sclose(sp);
    H5Dclose(ds);
  }
  H5Fclose(f);
  return out;
}


inline std::string source_path(const std::string& rel) { return std::string(MSPH_SOURCE_DIR) + "/" + rel; }

inline std::filesystem::path temp_dir(const std::string& name) {
  auto p = std::filesystem::temp_directory_path() / ("msph_test_" + name + "_" + std::to_string(::getpid()));
  std::filesystem::remove_all(p);
  std::filesystem::create_directories(p);
  return p;
}

inline std::string read_text(const std::filesystem::path& p) {
  std::ifstream in(p);
  if (!in) throw std::runtime_error("cannot read " + p.string());
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

inline void write_text(const std::filesystem::path& p, const std::string& s) {
  std::ofstream out(p);
  out << s;
}

// Runs the msph executable with arguments; returns the exit status, stderr text in err.
inline int run_msph(const std::string& args, std::string* err = nullptr, std::string* out = nullptr) {
  const auto dir = std::filesystem::temp_directory_path();
  const auto e = dir / ("msph_err_" + std::to_string(::getpid()));
  const auto o = dir / ("msph_out_" + std::to_string(::getpid()));
  const std::string cmd = std::string(MSPH_EXECUTABLE) + " " + args + " >" + o.string() + " 2>" + e.string();
  const int rc = std::system(cmd.c_str());
  if (err) *err = read_text(e);
  if (out) *out = read_text(o);
  return WIFEXITED(rc) ? WEXITSTATUS(rc) : -1;
}

// The columns of a CSV file with a header row (series.csv), by name: one vector per column, one
// entry per row. Throws when the file cannot be read or a cell is not a number.
inline std::map<std::string, std::vector<double>> read_csv_columns(const std::filesystem::path& p) {
  const auto cells = [](const std::string& line) {
    std::vector<std::string> out;
    std::stringstream ss(line);
    for (std::string cell; std::getline(ss, cell, ',');) out.push_back(cell);
    return out;
  };
  std::stringstream csv(read_text(p));
  std::string line;
  std::getline(csv, line);
  const std::vector<std::string> head = cells(line);
  std::map<std::string, std::vector<double>> cols;
  for (const auto& h : head) cols[h];
  while (std::getline(csv, line)) {
    const std::vector<std::string> c = cells(line);
    if (c.size() != head.size()) throw std::runtime_error(p.string() + ": a row of " + std::to_string(c.size()) + " cells");
    for (std::size_t k = 0; k < head.size(); ++k) cols[head[k]].push_back(std::stod(c[k]));
  }
  return cols;
}

// The number stored under "key" in a JSON text (first occurrence); NaN for null.
inline double json_number(const std::string& json, const std::string& key) {
  const std::regex re("\"" + key + "\"\\s*:\\s*([-+0-9.eE]+|null)");
  std::smatch m;
  if (!std::regex_search(json, m, re)) throw std::runtime_error("no key " + key + " in JSON");
  return m[1] == "null" ? std::nan("") : std::stod(m[1]);
}

}  // namespace msph::test
