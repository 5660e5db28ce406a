#pragma once
#include <string>
#include <vector>

namespace glissade::io {

/// A CSV file with a header row: cells kept as text, read as numbers on demand.
class CsvTable {
 public:
  /// Reads path; throws LoadError naming the file and line of a ragged row. Blank lines are
  /// skipped.
  static CsvTable read(const std::string& path);

  const std::string& path() const { return path_; }
  const std::vector<std::string>& header() const { return header_; }
  size_t rows() const { return cells_.size(); }
  /// Column index, -1 if absent.
  int column(const std::string& name) const;
  const std::string& text(size_t row, int col) const { return cells_[row][col]; }
  /// The cell as a finite number; throws LoadError "file:line: column 'x': expected a finite
  /// number, got 'nan'".
  double number(size_t row, int col) const;
  /// File line of a row, for messages.
  int line(size_t row) const { return lines_[row]; }

 private:
  std::string path_;
  std::vector<std::string> header_;
  std::vector<std::vector<std::string>> cells_;
  std::vector<int> lines_;  ///< file line of each row (rows)
};

/// Formats one CSV row of numbers (12 significant digits: well below every tolerance checked).
std::string csvRow(const std::vector<double>& values);

}  // namespace glissade::io
