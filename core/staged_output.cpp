#include "core/staged_output.h"

#include <signal.h>
#include <unistd.h>

#include <fmt/format.h>

#include <algorithm>
#include <cerrno>
#include <filesystem>
#include <system_error>

#include "core/error.h"
#include "core/host_name.h"

namespace ivrl {

namespace fs = std::filesystem;

StagedOutput::StagedOutput(const std::string& out, const std::string& what)
    : out_(out), what_(what), own_prefix_(fmt::format(".{}.tmp-{}-", what, host_name())) {
  remove_leftovers();
  path_ = (fs::path(out) / fmt::format("{}{}", own_prefix_, ::getpid())).string();
  fs::remove_all(path_);
  if (!fs::create_directory(path_)) {  // mkdir itself: nothing planted at the name since the removal is used
    throw IoError(fmt::format("{}: appeared while the {} was starting; another process is writing here", path_, what));
  }
}

StagedOutput::~StagedOutput() {
  std::error_code ignored;
  fs::remove_all(path_, ignored);
}

void StagedOutput::publish(const std::vector<std::string>& files) const {
  for (const std::string& f : files) {
    const fs::path to = fs::path(out_) / f;
    const fs::file_type type = fs::symlink_status(to).type();
    if (type != fs::file_type::not_found && type != fs::file_type::regular && type != fs::file_type::symlink) {
      throw UsageError(
          fmt::format("{}: is not a regular file, and the {} would write it; remove it or choose "
                      "another output directory",
                      to.string(), what_));
    }
  }
  for (const std::string& f : files) fs::rename(fs::path(path_) / f, fs::path(out_) / f);
}

namespace {

// True when `text` is a pid: 1 to 9 digits.
bool is_pid(const std::string& text) {
  return !text.empty() && text.size() < 10 &&
         std::all_of(text.begin(), text.end(), [](char c) { return c >= '0' && c <= '9'; });
}

}  // namespace

void StagedOutput::remove_leftovers() const {
  // Versions before the host was part of the name wrote .WHAT.tmp-PID: taken as this host's.
  const std::string legacy_prefix = fmt::format(".{}.tmp-", what_);
  for (const auto& entry : fs::directory_iterator(out_)) {
    if (entry.symlink_status().type() != fs::file_type::directory) continue;
    const std::string name = entry.path().filename().string();
    const std::string pid = name.rfind(own_prefix_, 0) == 0     ? name.substr(own_prefix_.size())
                            : name.rfind(legacy_prefix, 0) == 0 ? name.substr(legacy_prefix.size())
                                                                : std::string();
    if (is_pid(pid) && ::kill(std::stoi(pid), 0) != 0 && errno == ESRCH) fs::remove_all(entry.path());
  }
}

}  // namespace ivrl
