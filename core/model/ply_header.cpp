#include "core/model/ply_header.h"

#include <fstream>
#include <set>
#include <sstream>
#include <vector>

namespace glissade::model {

namespace {

bool isType(const std::string& t) {
  static const std::set<std::string> types = {
      "char", "uchar", "short", "ushort", "int",   "uint",   "float",   "double",
      "int8", "uint8", "int16", "uint16", "int32", "uint32", "float32", "float64"};
  return types.count(t) > 0;
}

bool isCount(const std::string& s) {
  return !s.empty() && s.size() < 12 && s.find_first_not_of("0123456789") == std::string::npos;
}

}  // namespace

std::string plyHeaderError(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::string line;
  int n = 0;
  bool format = false, element = false;
  // Headers are a few dozen lines; a megabyte without end_header is no header.
  for (size_t read = 0; std::getline(in, line) && read < (1u << 20); read += line.size() + 1) {
    ++n;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    std::istringstream words(line);
    std::vector<std::string> w;
    for (std::string s; words >> s;) w.push_back(s);
    const std::string at = std::to_string(n) + ": ";
    if (n == 1) {
      if (line != "ply") return at + "expected 'ply'";
      continue;
    }
    if (w.empty()) return at + "expected a header line, got an empty one";
    if (w[0] == "comment" || w[0] == "obj_info") continue;
    if (w[0] == "end_header")
      return format && element ? "" : at + "expected a format and an element first";
    if (w[0] == "format") {
      if (format || w.size() != 3 || w[2] != "1.0" ||
          (w[1] != "ascii" && w[1] != "binary_little_endian" && w[1] != "binary_big_endian"))
        return at + "expected one 'format ascii|binary_little_endian|binary_big_endian 1.0'";
      format = true;
    } else if (w[0] == "element") {
      if (w.size() != 3 || !isCount(w[2])) return at + "expected 'element NAME COUNT'";
      element = true;
    } else if (w[0] == "property") {
      const bool list = w.size() == 5 && w[1] == "list" && isType(w[2]) && isType(w[3]);
      if (!element || !(list || (w.size() == 3 && isType(w[1]))))
        return at + "expected 'property TYPE NAME' or 'property list TYPE TYPE NAME' in an element";
    } else {
      return at + "expected comment, obj_info, format, element, property or end_header, got '" +
             w[0] + "'";
    }
  }
  return std::to_string(n) + ": expected end_header";
}

}  // namespace glissade::model
