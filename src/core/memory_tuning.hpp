// How the process's allocator treats the large arrays a run frees and allocates again every step.
// glibc hands blocks above its mmap threshold (128 KiB, rising only slowly) back to the system when they are freed,
// and the next step faults them in again, page by page: at 1,000,000 particles that made a step 4 times slower per
// particle than at 100,000 (bench/, measured). Raising the mmap and trim thresholds keeps freed memory in the
// heap for reuse. Called once by the programs (swesph, the benchmarks); it changes speed only, never results.
#pragma once

namespace swesph {

void keep_freed_memory_for_reuse();

}  // namespace swesph
