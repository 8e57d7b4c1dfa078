// Reading the CSV files that profile and bench write, for the tests that check them.
#pragma once

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

// Every line of a text file, without the line ends.
inline std::vector<std::string> lines(const std::filesystem::path& path) {
  std::ifstream in(path);
  std::vector<std::string> out;
  for (std::string line; std::getline(in, line);) out.push_back(line);
  return out;
}

// Cells of one CSV line; quotes (around names with commas) are dropped.
inline std::vector<std::string> split_csv(const std::string& line) {
  std::vector<std::string> cells(1);
  bool quoted = false;
  for (char c : line) {
    if (c == '"')
      quoted = !quoted;
    else if (c == ',' && !quoted)
      cells.emplace_back();
    else
      cells.back() += c;
  }
  return cells;
}
