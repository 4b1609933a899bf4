#include "link/link_failure.hpp"

#include <cerrno>

namespace imu::link {

LinkFailure failureFromErrno(int error) {
    switch (error) {
        case 0:
            return LinkFailure::None;
        case ECONNREFUSED:
            return LinkFailure::Refused;
        case ENOENT:
        case ENODEV:
        case ENXIO:
            return LinkFailure::NoSuchPort;
        case EACCES:
        case EPERM:
            return LinkFailure::PermissionDenied;
        case EBUSY:
            return LinkFailure::Busy;
        case ENOTTY:
            return LinkFailure::NotSerial;
        case EADDRINUSE:
            return LinkFailure::AddressInUse;
        case ENETUNREACH:
        case EHOSTUNREACH:
            return LinkFailure::Unreachable;
        case ETIMEDOUT:
            return LinkFailure::TimedOut;
        default:
            return LinkFailure::Other;
    }
}

const char* toString(LinkFailure failure) {
    switch (failure) {
        case LinkFailure::None:
            return "";
        case LinkFailure::Refused:
            return "connection refused";
        case LinkFailure::NoSuchPort:
            return "no such port";
        case LinkFailure::PermissionDenied:
            return "permission denied";
        case LinkFailure::Busy:
            return "device busy";
        case LinkFailure::NotSerial:
            return "not a serial port";
        case LinkFailure::AddressInUse:
            return "address in use";
        case LinkFailure::Unreachable:
            return "unreachable";
        case LinkFailure::TimedOut:
            return "timed out";
        case LinkFailure::UnknownHost:
            return "unknown host";
        case LinkFailure::Other:
            return "failed";
    }
    return "failed";
}

}  // namespace imu::link
