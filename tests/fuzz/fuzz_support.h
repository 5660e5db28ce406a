// Shared by the libFuzzer targets (tests/fuzz/*_fuzz.cpp). Each target writes its input to a
// file in a per-process scratch tree laid out like the source tree (resources/, scenes/ and the
// shipped robot's folder linked in), so that relative paths in the input resolve as they would
// for a user, and runs the real loader on it.
//
// The contract checked: a loader either returns a model whose numbers are all finite, or throws
// glissade::LoadError. Any other exception, a crash or a sanitizer report is a finding.
#pragma once
#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <filesystem>
#include <fstream>
#include <string>

#include "core/model/errors.h"

namespace glissade::fuzz {

namespace fs = std::filesystem;

inline fs::path sourceDir() {
  return fs::path(GLISSADE_SOURCE_DIR);
}

/// The scratch tree: ROOT/resources -> the source's, ROOT/scenes/* and ROOT/robot/* -> links to
/// each entry of scenes/ and of the shipped robot's folder. Made once per process.
inline const fs::path& scratch() {
  static const fs::path root = [] {
    const fs::path r = fs::temp_directory_path() / ("glissade_fuzz_" + std::to_string(::getpid()));
    fs::remove_all(r);
    fs::create_directories(r / "scenes");
    fs::create_directories(r / "robot");
    fs::create_directory_symlink(sourceDir() / "resources", r / "resources");
    for (const auto& e : fs::directory_iterator(sourceDir() / "scenes"))
      fs::create_symlink(e.path(), r / "scenes" / e.path().filename());
    for (const auto& e : fs::directory_iterator(sourceDir() / "resources/robots/hrp2c"))
      fs::create_symlink(e.path(), r / "robot" / e.path().filename());
    std::atexit([] { fs::remove_all(root); });
    return r;
  }();
  return root;
}

/// Writes the input to ROOT/rel and returns its path.
inline std::string writeInput(const uint8_t* data, size_t size, const std::string& rel) {
  const fs::path p = scratch() / rel;
  std::ofstream(p, std::ios::binary | std::ios::trunc)
      .write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  return p.string();
}

/// Reads a file of the source tree (seeds, fixed companions of an input).
inline std::string readSource(const std::string& rel) {
  std::ifstream in(sourceDir() / rel, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

[[noreturn]] inline void finding(const char* what, const std::string& detail) {
  std::fprintf(stderr, "FUZZ FINDING: %s: %s\n", what, detail.c_str());
  std::fflush(stderr);
  std::abort();
}

/// Runs a loader: LoadError is the expected answer to bad input; anything else is a finding.
template <typename F>
void expectLoadOrLoadError(F&& load) {
  try {
    load();
  } catch (const glissade::LoadError&) {
  } catch (const std::exception& e) {
    finding("an exception other than LoadError escaped the loader", e.what());
  } catch (...) {
    finding("a non-standard exception escaped the loader", "");
  }
}

}  // namespace glissade::fuzz
