#pragma once
// Names the calling thread (Linux: at most 15 characters shown), so that top, perf and the GUI's
// --bench can tell the link, the log writer and the GUI thread apart.
namespace imu::io {

void nameThisThread(const char* name);

}  // namespace imu::io
