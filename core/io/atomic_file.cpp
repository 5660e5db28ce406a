#include "core/io/atomic_file.h"

#include <filesystem>
#include <fstream>
#include <stdexcept>

namespace glissade::io {

void writeFileAtomic(const std::string& path, const std::string& text) {
  const std::string tmp = path + ".tmp";
  {
    std::ofstream out(tmp, std::ios::binary);
    if (!out) throw std::runtime_error(path + ": cannot write (does the folder exist?)");
    out << text;
    if (!out.flush()) throw std::runtime_error(path + ": write failed");
  }
  std::error_code ec;
  std::filesystem::rename(tmp, path, ec);
  if (ec) {
    std::filesystem::remove(tmp);
    throw std::runtime_error(path + ": cannot replace: " + ec.message());
  }
}

}  // namespace glissade::io
