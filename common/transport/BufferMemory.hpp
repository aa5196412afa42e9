#pragma once
// Every exchange allocates message buffers of the interface's size (encode, frame, decode) and
// frees them again. glibc serves blocks over 128 KiB with fresh mmap()s and gives freed memory
// back to the kernel, so each exchange page-faults its buffers in anew; on this machine that made
// one exchange of 10^5 vertices ~100x slower than the copy itself (bench/transport). Raising the
// mmap and trim thresholds keeps freed blocks in the heap for the next exchange.
#include <malloc.h>

namespace systole::transport {

inline void keepFreedMemory() {
  mallopt(M_MMAP_THRESHOLD, 512 << 20); // blocks up to 512 MiB from the heap (the max-frame size)
  mallopt(M_TRIM_THRESHOLD, 1 << 30);   // keep up to 1 GiB of freed heap for reuse
}

} // namespace systole::transport
