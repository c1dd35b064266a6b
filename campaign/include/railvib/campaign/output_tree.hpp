#pragma once
// A whole output folder tree that appears only when the campaign succeeds
// (DESIGN §6): everything is written into a hidden staging folder beside the
// target; commit() swaps it into place (a former target is moved aside and
// removed); destruction without commit() removes the staging folder.
#include <filesystem>

namespace railvib::campaign {

class OutputTree {
 public:
  /// Throws InputError (on the folder) when the staging folder cannot be made.
  explicit OutputTree(std::filesystem::path target);
  ~OutputTree();
  OutputTree(const OutputTree&) = delete;
  OutputTree& operator=(const OutputTree&) = delete;

  [[nodiscard]] const std::filesystem::path& staging() const noexcept { return staging_; }
  [[nodiscard]] const std::filesystem::path& target() const noexcept { return target_; }
  void commit();

 private:
  std::filesystem::path target_, staging_;
  bool committed_ = false;
};

}  // namespace railvib::campaign
