// See memory_tuning.hpp.
#include "core/memory_tuning.hpp"

#include <malloc.h>

namespace swesph {

void keep_freed_memory_for_reuse() {
  // 32 MiB is glibc's largest mmap threshold on 64-bit systems; the arrays of a 1,000,000-particle run are 8 MB.
  mallopt(M_MMAP_THRESHOLD, 32 * 1024 * 1024);
  mallopt(M_TRIM_THRESHOLD, 1024 * 1024 * 1024);
}

}  // namespace swesph
