#include "core/error.h"

#include <cerrno>

namespace ivrl {

int exit_code_for_errno(int error) {
  switch (error) {
    case ENOSPC:
    case EDQUOT:
    case EIO:
    case ENOMEM:
    case EFBIG:
      return kExitFailure;
    default:
      return kExitBadInput;
  }
}

std::string write_failure_fix(int error, bool resumable) {
  const char* then = resumable ? "; the run can resume" : " and rerun";
  switch (error) {
    case ENOSPC:
    case EDQUOT:
      return std::string(" (free some disk space") + then + ")";
    case EFBIG:
      return std::string(" (the file size limit, ulimit -f, was reached: raise it") + then + ")";
    default:
      return "";
  }
}

}  // namespace ivrl
