#include "link/serial_ports.hpp"

#include <algorithm>
#include <climits>
#include <cstdio>
#include <cstdlib>

#include <fcntl.h>
#include <libserialport.h>
#include <sys/stat.h>

#include "link/termios_port.hpp"

namespace imu::link {
namespace {

std::string text(const char* s) {
    return s ? std::string(s) : std::string();
}

PortInfo infoFrom(sp_port* port) {
    PortInfo info;
    info.name = text(sp_get_port_name(port));
    info.description = text(sp_get_port_description(port));
    switch (sp_get_port_transport(port)) {
        case SP_TRANSPORT_USB: {
            info.transport = "usb";
            int vid = 0, pid = 0;
            if (sp_get_port_usb_vid_pid(port, &vid, &pid) == SP_OK) {
                info.usbVid = vid;
                info.usbPid = pid;
            }
            info.serialNumber = text(sp_get_port_usb_serial(port));
            info.manufacturer = text(sp_get_port_usb_manufacturer(port));
            info.product = text(sp_get_port_usb_product(port));
            break;
        }
        case SP_TRANSPORT_BLUETOOTH:
            info.transport = "bluetooth";
            break;
        default:
            info.transport = "native";
            break;
    }
    return info;
}

}  // namespace

std::string PortInfo::usbId() const {
    if (usbVid < 0 || usbPid < 0) return {};
    char buffer[16];
    std::snprintf(buffer, sizeof buffer, "%04x:%04x", usbVid & 0xffff, usbPid & 0xffff);
    return buffer;
}

std::vector<PortInfo> listSerialPorts() {
    std::vector<PortInfo> ports;
    sp_port** list = nullptr;
    if (sp_list_ports(&list) != SP_OK || list == nullptr) return ports;
    for (sp_port** p = list; *p != nullptr; ++p) ports.push_back(infoFrom(*p));
    sp_free_port_list(list);
    std::sort(ports.begin(), ports.end(),
              [](const PortInfo& a, const PortInfo& b) { return a.name < b.name; });
    return ports;
}

std::optional<PortInfo> describePort(const std::string& path) {
    struct stat st {};
    if (::stat(path.c_str(), &st) != 0 || !S_ISCHR(st.st_mode)) return std::nullopt;
    if (!isPseudoTerminal(path)) {
        sp_port* port = nullptr;
        if (sp_get_port_by_name(path.c_str(), &port) == SP_OK) {
            PortInfo info = infoFrom(port);
            info.name = path;
            sp_free_port(port);
            return info;
        }
    }
    PortInfo info;
    info.name = path;
    char resolved[PATH_MAX];
    const bool pty = isPseudoTerminal(path);
    info.transport = pty ? "pty" : "tty";
    info.description = pty ? "pseudo-terminal" : "terminal device";
    if (::realpath(path.c_str(), resolved) != nullptr && path != resolved) {
        info.description += std::string(" -> ") + resolved;
    }
    return info;
}

std::optional<PortInfo> findSameDevice(const PortInfo& wanted, const std::vector<PortInfo>& ports) {
    if (wanted.usbVid < 0) return std::nullopt;
    if (!wanted.serialNumber.empty()) {
        for (const auto& port : ports) {
            if (port.serialNumber == wanted.serialNumber && port.usbVid == wanted.usbVid &&
                port.usbPid == wanted.usbPid) {
                return port;
            }
        }
        return std::nullopt;
    }
    std::optional<PortInfo> match;
    for (const auto& port : ports) {
        if (port.usbVid == wanted.usbVid && port.usbPid == wanted.usbPid) {
            if (match) return std::nullopt;  // ambiguous: two identical adapters
            match = port;
        }
    }
    return match;
}

}  // namespace imu::link
