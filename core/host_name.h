#pragma once
// This machine's name as one safe file-name component: what tells files of processes on different hosts
// apart when they share a directory (event files, a report's staging directory).

#include <string>

namespace ivrl {

/// gethostname() when it is at most 64 characters of [A-Za-z0-9_.-]; otherwise its first 55 characters (others
/// written as '_') and the CRC-32C of the whole name in 8 hex digits; "localhost" when it cannot be read.
std::string host_name();

}  // namespace ivrl
