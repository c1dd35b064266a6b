// Placeholder until the analyze command lands.
#include <iostream>

#include "cli.hpp"

namespace railvib::cli {
int run_analyze(int, char**) {
  std::cerr << "railvib analyze: not available in this build yet\n";
  return 1;
}
}  // namespace railvib::cli
