// Placeholder until the vehicle command lands.
#include <iostream>

#include "cli.hpp"

namespace railvib::cli {
int run_vehicle(int, char**) {
  std::cerr << "railvib vehicle: not available in this build yet\n";
  return 1;
}
}  // namespace railvib::cli
