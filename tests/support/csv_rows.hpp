// The whole rows of a CSV file's text cut short (a full disk, a crash): the
// text up to its last newline, each row with the header's number of columns.
#pragma once

#include <algorithm>
#include <sstream>
#include <stdexcept>
#include <string>

namespace fahv::testing {

/// Rows after the header up to the last newline; throws std::runtime_error
/// naming the first row whose column count differs from the header's.
inline int whole_csv_rows(const std::string& text) {
  std::istringstream lines(text.substr(0, text.rfind('\n') + 1));
  std::string line;
  std::getline(lines, line);
  const auto columns = std::count(line.begin(), line.end(), ',');
  int rows = 0;
  for (; std::getline(lines, line); ++rows) {
    if (std::count(line.begin(), line.end(), ',') != columns)
      throw std::runtime_error("row " + std::to_string(rows) + " is not whole: " + line);
  }
  return rows;
}

}  // namespace fahv::testing
