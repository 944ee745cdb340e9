#pragma once
// A set of output files written all or nothing: they are written into a staging directory inside the output
// directory, OUT/.WHAT.tmp-HOST-PID, and renamed into OUT together once all exist. Destroying the object removes
// the staging directory with whatever is in it, so a failure half way (a tool that fails, a full disk) leaves
// OUT as it was. Staging directories of killed processes on this host are removed when the next one starts;
// another host's are left alone (its pids are not this one's), except directories in the form versions before
// the host was in the name used (OUT/.WHAT.tmp-PID), which are taken as this host's.

#include <string>
#include <vector>

namespace ivrl {

class StagedOutput {
 public:
  /// Creates OUT/.`what`.tmp-HOST-PID (mkdir'ed by this call; OUT must exist), after removing this host's
  /// staging directories whose process is gone. Throws IoError when the name appears meanwhile.
  StagedOutput(const std::string& out, const std::string& what);
  ~StagedOutput();
  StagedOutput(const StagedOutput&) = delete;
  StagedOutput& operator=(const StagedOutput&) = delete;

  /// The staging directory: write the files here.
  const std::string& path() const { return path_; }

  /// Renames `files` (names in the staging directory) into OUT, in order (put the file that says the set is
  /// complete last). Every destination is checked first (absent, a regular file or a link): UsageError naming
  /// the first that is not, and nothing moved.
  void publish(const std::vector<std::string>& files) const;

 private:
  void remove_leftovers() const;

  std::string out_, what_, own_prefix_, path_;
};

}  // namespace ivrl
