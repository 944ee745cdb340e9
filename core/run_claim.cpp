#include "core/run_claim.h"

#include <filesystem>
#include <system_error>

namespace ivrl {

namespace fs = std::filesystem;

RunClaim::RunClaim(const std::string& path)
    : created_((RunDir::check_path(path), !fs::exists(path))),
      marker_existed_(fs::exists(fs::symlink_status(fs::path(path) / RunDir::kMarker))),
      run_(RunDir::claim(path)) {}

RunClaim::~RunClaim() {
  if (committed_ || !run_.intact()) return;  // a directory put in its place since is not ours to remove
  std::error_code ignored;
  if (created_) {
    fs::remove_all(run_.path(), ignored);
  } else if (!marker_existed_) {
    fs::remove(run_.file(RunDir::kMarker), ignored);
  }
}

}  // namespace ivrl
