#include "io/thread_name.hpp"

#include <pthread.h>

#include <cstring>

namespace imu::io {

void nameThisThread(const char* name) {
    char shortName[16] = {};
    std::strncpy(shortName, name, sizeof shortName - 1);
    pthread_setname_np(pthread_self(), shortName);
}

}  // namespace imu::io
