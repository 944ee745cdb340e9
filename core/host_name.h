#pragma once
// This machine's name as one safe file-name component: what tells files of processes on different hosts
// apart when they share a directory (event files, a report's staging directory).

#include <string>

namespace ivrl {

/// gethostname() with every character outside [A-Za-z0-9_.-] written as '_' and at most 64 characters;
/// "localhost" when the name cannot be read or is empty.
std::string host_name();

}  // namespace ivrl
