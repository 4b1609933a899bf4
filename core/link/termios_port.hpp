#pragma once
// POSIX termios access to tty devices libserialport refuses (pseudo-terminals): raw mode, 8N1,
// no flow control, the standard rates up to 921600 baud.
#include <string>

namespace imu::link {

// Opens `path` non-blocking in raw 8N1 at `baud`. Returns the fd, or -1 with `error` set.
int openTermios(const std::string& path, int baud, std::string& error);

// Sets both directions to `baud` and discards pending input. False (with `error`) for a rate
// termios has no constant for.
bool setTermiosBaud(int fd, int baud, std::string& error);

// The baud rate termios reports for the fd's output direction (0 if unknown).
int termiosBaud(int fd);

// True when `path` (after following symlinks) is a pseudo-terminal slave, /dev/pts/N.
bool isPseudoTerminal(const std::string& path);

}  // namespace imu::link
