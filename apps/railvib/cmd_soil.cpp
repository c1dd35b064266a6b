// Placeholder until the soil command lands.
#include <iostream>

#include "cli.hpp"

namespace railvib::cli {
int run_soil(int, char**) {
  std::cerr << "railvib soil: not available in this build yet\n";
  return 1;
}
}  // namespace railvib::cli
