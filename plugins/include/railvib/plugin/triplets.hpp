// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Triplet lists, how the track, the coupled system and the foundations
// assemble their sparse M, C and K (entries at the same place are summed).
#include <vector>

#include <Eigen/SparseCore>

namespace railvib::sdk {

using Triplets = std::vector<Eigen::Triplet<double>>;

/// The n×n matrices M, C, K of a second-order system from their triplets.
inline void matrices_from_triplets(int n, const Triplets& m, const Triplets& c, const Triplets& k,
                                   Eigen::SparseMatrix<double>& M, Eigen::SparseMatrix<double>& C,
                                   Eigen::SparseMatrix<double>& K) {
  for (auto [triplets, matrix] : {std::pair{&m, &M}, std::pair{&c, &C}, std::pair{&k, &K}}) {
    matrix->resize(n, n);
    matrix->setFromTriplets(triplets->begin(), triplets->end());
  }
}

}  // namespace railvib::sdk

// The names before the SDK had one namespace (issue 22), for existing plugins and code.
namespace railvib {
using sdk::Triplets;
using sdk::matrices_from_triplets;
}  // namespace railvib
