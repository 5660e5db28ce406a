#include "app/cli/cli_util.h"

#include <chrono>
#include <iostream>

namespace glissade::cli {

void printJson(const nlohmann::json& j) {
  std::cout << j.dump(2) << "\n";
}

double now() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

}  // namespace glissade::cli
