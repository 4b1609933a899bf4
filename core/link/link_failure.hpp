#pragma once
// Why a link could not be opened (or was lost), in the words a user acts on: "connection
// refused", "no such port", "permission denied", "device busy". Links set it beside their error
// text; the ground station shows it in the toolbar, the full text (with the fix) in the status bar.
namespace imu::link {

enum class LinkFailure {
    None,
    Refused,           // ECONNREFUSED: nothing listens on that TCP port
    NoSuchPort,        // ENOENT, ENODEV, ENXIO: the device is not there
    PermissionDenied,  // EACCES, EPERM
    Busy,              // EBUSY: another program holds the port
    NotSerial,         // ENOTTY: the path is not a serial port
    AddressInUse,      // EADDRINUSE: the UDP port to listen on is taken
    Unreachable,       // ENETUNREACH, EHOSTUNREACH
    TimedOut,          // ETIMEDOUT, or no answer to the connect
    UnknownHost,       // the name does not resolve
    Other,
};

LinkFailure failureFromErrno(int error);

// "connection refused", "no such port", ...; "" for None.
const char* toString(LinkFailure failure);

}  // namespace imu::link
