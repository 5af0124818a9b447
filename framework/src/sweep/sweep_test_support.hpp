// Helpers of the sweep tests (sweep_test.cpp, sweep_mpi_test.cpp): the table, its columns, a
// fresh output directory.
#pragma once
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace sweep_test {

/// DIR/sweep.csv as rows of fields (no field of the sweep tables is quoted).
inline std::vector<std::vector<std::string>> read_csv(const std::string& path) {
  std::vector<std::vector<std::string>> rows;
  std::ifstream in(path);
  for (std::string line; std::getline(in, line);) {
    std::vector<std::string> r;
    std::istringstream is(line);
    for (std::string f; std::getline(is, f, ',');) r.push_back(f);
    if (!line.empty() && line.back() == ',') r.push_back("");
    rows.push_back(r);
  }
  return rows;
}

inline std::size_t column(const std::vector<std::string>& head, const std::string& name) {
  for (std::size_t i = 0; i < head.size(); ++i)
    if (head[i] == name) return i;
  ADD_FAILURE() << "no column " << name;
  return 0;
}

/// $TMPDIR/rotorlab_sweep_TAG, removed.
inline std::string fresh(const std::string& tag) {
  const std::filesystem::path d = std::filesystem::temp_directory_path() / ("rotorlab_sweep_" + tag);
  std::filesystem::remove_all(d);
  return d.string();
}

}  // namespace sweep_test
