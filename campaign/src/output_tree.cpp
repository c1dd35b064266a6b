#include <railvib/campaign/output_tree.hpp>

#include <unistd.h>

#include <railvib/core/error.hpp>

namespace railvib::campaign {

namespace fs = std::filesystem;

OutputTree::OutputTree(fs::path target) : target_(fs::absolute(std::move(target)).lexically_normal()) {
  if (target_.filename().empty()) target_ = target_.parent_path();
  std::error_code ec;
  fs::create_directories(target_.parent_path(), ec);
  if (ec) throw InputError({target_.parent_path().string(), 0, 0}, "", "cannot create this folder: " + ec.message());
  staging_ = target_.parent_path() / ("." + target_.filename().string() + ".railvib-partial-" + std::to_string(::getpid()));
  fs::remove_all(staging_, ec);
  fs::create_directories(staging_, ec);
  if (ec) throw InputError({staging_.string(), 0, 0}, "", "cannot create this folder: " + ec.message());
}

OutputTree::~OutputTree() {
  std::error_code ec;
  if (!committed_) fs::remove_all(staging_, ec);
}

void OutputTree::commit() {
  std::error_code ec;
  const fs::path old = target_.parent_path() / ("." + target_.filename().string() + ".railvib-old-" + std::to_string(::getpid()));
  const bool had = fs::exists(target_, ec);
  if (had) {
    fs::rename(target_, old, ec);
    if (ec) throw InputError({target_.string(), 0, 0}, "", "cannot replace the output folder: " + ec.message());
  }
  fs::rename(staging_, target_, ec);
  if (ec) {
    if (had) fs::rename(old, target_, ec);
    throw InputError({target_.string(), 0, 0}, "", "cannot move the results into place: " + ec.message());
  }
  committed_ = true;
  if (had) fs::remove_all(old, ec);
}

}  // namespace railvib::campaign
