#include "link/serial_access.hpp"

#include <grp.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cstring>
#include <vector>

namespace imu::link {
namespace {

bool processHasGroup(gid_t gid) {
    if (::getegid() == gid) return true;
    const int n = ::getgroups(0, nullptr);
    if (n <= 0) return false;
    std::vector<gid_t> groups(static_cast<std::size_t>(n));
    const int got = ::getgroups(n, groups.data());
    for (int i = 0; i < got; ++i)
        if (groups[static_cast<std::size_t>(i)] == gid) return true;
    return false;
}

// Listed as a member in the group database (e.g. after usermod), whether or not this login
// session has picked it up yet.
bool userListedIn(const group& g) {
    const char* user = ::getenv("USER");
    if (user == nullptr || g.gr_mem == nullptr) return false;
    for (char** m = g.gr_mem; *m != nullptr; ++m)
        if (std::strcmp(*m, user) == 0) return true;
    return false;
}

std::string permissionHint(const std::string& path) {
    struct stat st {};
    if (::stat(path.c_str(), &st) != 0) return {};
    const group* g = ::getgrgid(st.st_gid);
    const std::string name = g != nullptr ? g->gr_name : std::to_string(st.st_gid);
    const std::string owner = path + " belongs to group '" + name + "'";
    if (st.st_gid == 0 || (st.st_mode & S_IRWXG) == 0)
        return owner + " and only its owner may open it: check the udev rule (" + kUdevRuleName +
               " sets GROUP and MODE)";
    if (processHasGroup(st.st_gid))
        return owner +
               ", which this program is in; the port's mode forbids it (check the udev "
               "rule " +
               std::string(kUdevRuleName) + ")";
    if (g != nullptr && userListedIn(*g))
        return owner + ": you were added to it, log out and in again (or run 'newgrp " + name +
               "') for it to take effect";
    return owner + ": add yourself with 'sudo usermod -aG " + name +
           " $USER', then log out and in again";
}

}  // namespace

std::string serialAccessHint(const std::string& path, LinkFailure failure) {
    switch (failure) {
        case LinkFailure::PermissionDenied:
            return permissionHint(path);
        case LinkFailure::Busy:
            return "Another program holds " + path +
                   " (ModemManager probes every new ttyACM port for a few seconds: wait, stop it "
                   "with 'sudo systemctl stop ModemManager', or install the udev rule " +
                   kUdevRuleName + " so it leaves the board alone)";
        default:
            return {};
    }
}

}  // namespace imu::link
