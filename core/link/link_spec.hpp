#pragma once
// Link specifications as typed by the user (command line, connection dialog):
//   serial:/dev/ttyUSB0:921600   serial:/dev/ttyUSB0:auto   serial:/dev/ttyUSB0 (= auto)
//   /dev/ttyUSB0[:BAUD|:auto]    tcp:HOST:PORT   udp:PORT (listen)   udp:HOST:PORT (send to)
//   replay:PATH (a .tlog played back as a link)
//   lossy:PCT[:SEED]:SPEC (SPEC losing PCT % of its MAVLink frames each way, for testing)
// HOST may be a name, an IPv4 address or a bracketed IPv6 address ([::1]).
#include <optional>
#include <string>
#include <string_view>

namespace imu::link {

enum class LinkKind { Serial, Tcp, Udp, Replay };

struct LinkSpec {
    LinkKind kind{LinkKind::Serial};
    std::string path;  // serial; replay (the .tlog)
    std::string host;  // tcp; udp send-to (empty: udp listen)
    int port{0};       // tcp, udp
    int baud{0};       // serial; 0 with autoBaud
    bool autoBaud{false};
    int lossPercent{0};  // lossy: frames dropped each way, 0..100 (0: not lossy)
    unsigned lossSeed{1};

    bool operator==(const LinkSpec&) const = default;
};

struct LinkSpecResult {
    std::optional<LinkSpec> spec;
    std::string error;  // set when spec is empty, e.g. "bad TCP port '0' in 'tcp:host:0' ..."
    explicit operator bool() const { return spec.has_value(); }
};

LinkSpecResult parseLinkSpec(std::string_view text);

// The canonical text of a spec; parseLinkSpec(toString(s)) == s.
std::string toString(const LinkSpec& spec);

}  // namespace imu::link
