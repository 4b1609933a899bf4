#include "io/text_format.hpp"

#include <cstdarg>
#include <cstdio>

namespace imu::io {

void appendFormatted(std::string& out, const char* format, ...) {
    char small[256];
    std::va_list args;
    va_start(args, format);
    std::va_list again;
    va_copy(again, args);
    const int needed = std::vsnprintf(small, sizeof small, format, args);
    va_end(args);
    if (needed > 0 && static_cast<std::size_t>(needed) < sizeof small) {
        out.append(small, static_cast<std::size_t>(needed));
    } else if (needed > 0) {
        const std::size_t at = out.size();
        out.resize(at + static_cast<std::size_t>(needed) + 1);
        std::vsnprintf(out.data() + at, static_cast<std::size_t>(needed) + 1, format, again);
        out.resize(at + static_cast<std::size_t>(needed));
    }
    va_end(again);
}

}  // namespace imu::io
