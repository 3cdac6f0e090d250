// Shared by the glyph tools: CPU time of the calling thread.
#pragma once

#include <ctime>

// Seconds of CPU time of this thread: unlike wall time, it does not count time the thread
// waits for a core (the build machines are shared).
inline double cpuSeconds() {
  timespec ts;
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return double(ts.tv_sec) + 1e-9 * double(ts.tv_nsec);
}
