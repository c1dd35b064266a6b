// Free-field velocity for a Thalys-length passage: 160 sleepers, ~4 s of
// quasi-static forces at 1 kHz, 5 receivers, 0–250 Hz, through the
// `railvib freefield` command (built next to this program). Target (issue
// 5): at most 10 s on both cores. Prints the chain's own time (the
// command's report) and the wall time of the whole command.
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

int main(int, char** argv) {
  namespace fs = std::filesystem;
  const fs::path cli = fs::absolute(argv[0]).parent_path() / "railvib";
  const fs::path dir = fs::temp_directory_path() / "railvib-soil-freefield-bench";
  fs::create_directories(dir);
  std::ofstream(dir / "study.toml") << R"(format = 1
[track]
sleepers = 160
spacing = 0.6
[track.rail]
E = 210e9
I = 3055e-8
rho = 7850
A = 63.9e-4
[track.railpad]
k = 120e6
c = 4e3
[track.sleeper]
mass = 150
length = 2.6
width = 0.3
[track.ballast]
k = 47e6
c = 72e3
[foundation]
model = "clm"
mass = 460
k = 40e6
c = 426e3
k_coupling = 63e6
c_coupling = -73e3
[soil]
layers = [
  { thickness = 2.7, E = 129e6, nu = 0.3, rho = 1600, damping = 0.025 },
  { thickness = 3.9, E = 227e6, nu = 0.3, rho = 2000, damping = 0.025 },
  { E = 659e6, nu = 0.3, rho = 2000, damping = 0.025 },
]
receivers = [9.0, 15.0, 18.0, 23.0, 25.0]
)";
  const std::string cmd = cli.string() + " freefield " + (dir / "study.toml").string() +
                          " --synthetic --duration 4.0 --f-max 250 -o " + (dir / "out").string();
  const auto t0 = std::chrono::steady_clock::now();
  const int rc = std::system(cmd.c_str());
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::printf("soil_freefield: whole command (study, synthetic forces, chain, metrics, CSV) %.2f s wall (target <= 10 s)\n", wall);
  fs::remove_all(dir);
  return rc == 0 ? 0 : 1;
}
