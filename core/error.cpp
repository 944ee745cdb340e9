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

}  // namespace ivrl
