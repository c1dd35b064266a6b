# SPDX-License-Identifier: BSD-3-Clause
# railvib::io: what the commands write around the physics: the atomic output
# folder, the files of a run (io/run_output.hpp: CSV or .npz through libzip)
# and the gnuplot launcher (CSV numbers are the kernel's, io/csv.hpp).
railvib_library(io)
target_link_libraries(railvib_io PUBLIC railvib_kernel PRIVATE OpenSSL::Crypto PkgConfig::LIBZIP)
