#pragma once
// How much memory the machine can give a run, and the check every large allocation plan goes through.

#include <cstdint>
#include <string>

namespace ivrl {

/// Bytes the kernel reports as available to new allocations (MemAvailable in /proc/meminfo; the physical
/// memory when that cannot be read).
std::uint64_t available_memory_bytes();

/// `bytes` as "7.1 GB" / "512 MB" / "12 kB".
std::string format_bytes(std::uint64_t bytes);

}  // namespace ivrl
