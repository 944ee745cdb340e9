#pragma once
// Process-wide allocator policy, applied first thing by every executable (DESIGN.md, performance rules).

namespace ivrl {

/// Keeps glibc from returning large tensor temporaries to the kernel on every free (mmap/munmap and page
/// faults on reuse): raises M_MMAP_THRESHOLD to 64 MiB and M_TRIM_THRESHOLD to 256 MiB. Measured here on
/// Adam over 1.7 M parameters: 53 ms per step by default, 2.7 ms with this. Returns false if glibc refused.
bool configure_allocator();

}  // namespace ivrl
