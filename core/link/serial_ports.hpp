#pragma once
// Serial port enumeration (libserialport) plus user-given tty paths such as pseudo-terminal
// symlinks, which libserialport does not list.
#include <optional>
#include <string>
#include <vector>

namespace imu::link {

struct PortInfo {
    std::string name;         // path to open: /dev/ttyUSB0, /tmp/imu-sitl.pty
    std::string description;  // human-readable: "CP2102 USB to UART Bridge Controller"
    std::string transport;    // "usb", "native", "bluetooth", "pty", "tty"
    int usbVid{-1};           // -1 when not a USB device
    int usbPid{-1};
    std::string serialNumber;  // USB serial number, empty if none
    std::string manufacturer;
    std::string product;

    // "10c4:ea60" or "" when not USB.
    std::string usbId() const;
    bool operator==(const PortInfo&) const = default;
};

// Every port libserialport finds, sorted by name.
std::vector<PortInfo> listSerialPorts();

// A port by path: libserialport's description when it knows the port, otherwise a plain tty
// (pseudo-terminals and their symlinks). Empty when the path does not exist or is no tty.
std::optional<PortInfo> describePort(const std::string& path);

// The listed port that is the same USB device as `wanted`: same serial number if it has one,
// otherwise the only port with the same VID:PID.
std::optional<PortInfo> findSameDevice(const PortInfo& wanted, const std::vector<PortInfo>& ports);

}  // namespace imu::link
