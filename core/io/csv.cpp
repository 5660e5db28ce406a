#include "core/io/csv.h"

#include <charconv>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>

#include "core/model/errors.h"

namespace glissade::io {

namespace {

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> out;
  std::string cell;
  std::istringstream in(line);
  while (std::getline(in, cell, ',')) {
    while (!cell.empty() && (cell.back() == '\r' || cell.back() == ' ')) cell.pop_back();
    while (!cell.empty() && cell.front() == ' ') cell.erase(cell.begin());
    out.push_back(cell);
  }
  if (!line.empty() && line.back() == ',') out.emplace_back();
  return out;
}

}  // namespace

CsvTable CsvTable::read(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw LoadError(path + ": cannot open");
  CsvTable t;
  t.path_ = path;
  std::string line;
  if (!std::getline(in, line)) throw LoadError(path + ": empty file, expected a header row");
  t.header_ = split(line);
  int n = 1;
  while (std::getline(in, line)) {
    ++n;
    if (line.empty() || line == "\r") continue;
    auto row = split(line);
    if (row.size() != t.header_.size())
      throw LoadError(path + ":" + std::to_string(n) + ": expected " +
                      std::to_string(t.header_.size()) + " cells, got " +
                      std::to_string(row.size()));
    t.cells_.push_back(std::move(row));
    t.lines_.push_back(n);
  }
  return t;
}

int CsvTable::column(const std::string& name) const {
  for (size_t i = 0; i < header_.size(); ++i)
    if (header_[i] == name) return static_cast<int>(i);
  return -1;
}

double CsvTable::number(size_t row, int col) const {
  const std::string& s = cells_[row][col];
  double v = 0;
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  // from_chars reads "nan" and "inf": no column of ours can hold either.
  if (ec != std::errc() || end != s.data() + s.size() || !std::isfinite(v))
    throw LoadError(path_ + ":" + std::to_string(lines_[row]) + ": column '" + header_[col] +
                    "': expected a finite number, got '" + s + "'");
  return v;
}

std::string csvRow(const std::vector<double>& values) {
  std::string out;
  char buf[32];
  for (size_t i = 0; i < values.size(); ++i) {
    std::snprintf(buf, sizeof buf, "%.12g", values[i]);
    if (i) out += ',';
    out += buf;
  }
  return out;
}

}  // namespace glissade::io
