// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Unknown keys and the nearest valid one. A study table or a plugin's
// Parameters that holds a key nobody reads is refused, and the message names
// the key the user most likely meant ("`sleeper_count` is not a key of
// [track]; did you mean `sleepers`?"), so that a typo is not reported as the
// "missing" key it stands for.
//
// Nearness: the optimal-string-alignment distance (insertions, deletions,
// substitutions, adjacent transpositions; letter case ignored), accepted when
// it is at most half the written key's length, or when the two share a
// prefix of at least 4 characters covering 60 % of the valid key (a typed
// suffix: `sleeper_count` for `sleepers`). Among accepted keys the one of the
// same kind (a value for a value, a table for a table) wins, then the
// smallest distance, then the longest shared prefix, then the first listed.
#include <algorithm>
#include <cctype>
#include <cstddef>
#include <string>
#include <vector>

namespace railvib::sdk::keys {

/// Optimal-string-alignment distance between a and b, ignoring letter case.
[[nodiscard]] inline std::size_t distance(const std::string& a, const std::string& b) {
  const std::size_t n = a.size(), m = b.size();
  std::vector<std::vector<std::size_t>> d(n + 1, std::vector<std::size_t>(m + 1));
  auto lower = [](char c) { return static_cast<char>(std::tolower(static_cast<unsigned char>(c))); };
  for (std::size_t i = 0; i <= n; ++i) d[i][0] = i;
  for (std::size_t j = 0; j <= m; ++j) d[0][j] = j;
  for (std::size_t i = 1; i <= n; ++i) {
    for (std::size_t j = 1; j <= m; ++j) {
      const std::size_t cost = lower(a[i - 1]) == lower(b[j - 1]) ? 0 : 1;
      d[i][j] = std::min({d[i - 1][j] + 1, d[i][j - 1] + 1, d[i - 1][j - 1] + cost});
      if (i > 1 && j > 1 && lower(a[i - 1]) == lower(b[j - 2]) && lower(a[i - 2]) == lower(b[j - 1]))
        d[i][j] = std::min(d[i][j], d[i - 2][j - 2] + 1);
    }
  }
  return d[n][m];
}

/// A valid key and whether it names a sub-table.
struct Candidate {
  std::string key;
  bool is_table = false;
};

/// The valid key nearest to `written` under the rule above, or "" if none is
/// near enough.
[[nodiscard]] inline std::string nearest(const std::string& written, bool written_is_table,
                                         const std::vector<Candidate>& valid) {
  const Candidate* best = nullptr;
  std::size_t best_d = 0, best_p = 0;
  bool best_kind = false;
  for (const auto& c : valid) {
    if (c.key == written) continue;
    const std::size_t d = distance(written, c.key);
    std::size_t p = 0;
    while (p < written.size() && p < c.key.size() &&
           std::tolower(static_cast<unsigned char>(written[p])) == std::tolower(static_cast<unsigned char>(c.key[p])))
      ++p;
    const bool close = 2 * d <= written.size() || (p >= 4 && 10 * p >= 6 * c.key.size());
    if (!close) continue;
    const bool kind = c.is_table == written_is_table;
    const bool better = best == nullptr || (kind && !best_kind) ||
                        (kind == best_kind && (d < best_d || (d == best_d && p > best_p)));
    if (better) {
      best = &c;
      best_d = d;
      best_p = p;
      best_kind = kind;
    }
  }
  return best ? best->key : std::string();
}

/// "`kk` is not a key of [foundation]; did you mean `k`?", or, with no near
/// key, "… (its keys: a, b, c)". `where` reads "[track]", "the top level", …
[[nodiscard]] inline std::string unknown_key_reason(const std::string& written, bool written_is_table,
                                                    const std::string& where, const std::vector<Candidate>& valid) {
  std::string s = "`" + written + "` is not a key of " + where;
  if (const std::string n = nearest(written, written_is_table, valid); !n.empty()) return s + "; did you mean `" + n + "`?";
  if (valid.empty()) return s + " (it takes no keys)";
  std::string all;
  for (const auto& c : valid) all += (all.empty() ? "" : ", ") + c.key;
  return s + " (its keys: " + all + ")";
}

}  // namespace railvib::sdk::keys

// The name before the SDK had one namespace (issue 22).
namespace railvib {
namespace keys = sdk::keys;
}  // namespace railvib
