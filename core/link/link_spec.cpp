#include "link/link_spec.hpp"

#include <charconv>
#include <limits>

namespace imu::link {
namespace {

constexpr int kMaxBaud = 12'000'000;

std::optional<int> parseNumber(std::string_view text) {
    int value = 0;
    const char* end = text.data() + text.size();
    const auto [ptr, ec] = std::from_chars(text.data(), end, value);
    if (text.empty() || ec != std::errc() || ptr != end) return std::nullopt;
    return value;
}

LinkSpecResult failure(std::string_view spec, const std::string& why) {
    return {std::nullopt, why + " in '" + std::string(spec) + "'"};
}

std::optional<int> parsePort(std::string_view text) {
    const auto port = parseNumber(text);
    if (!port || *port < 1 || *port > 65535) return std::nullopt;
    return port;
}

LinkSpecResult parseSerial(std::string_view spec, std::string_view rest) {
    LinkSpec out;
    out.kind = LinkKind::Serial;
    std::string_view path = rest;
    std::string_view baud = "auto";
    // The last ':' starts the baud field unless what follows looks like part of a path
    // (/dev/serial/by-path/pci-0000:00:14.0-usb-0:2:1.0-port0 has colons of its own).
    if (const auto colon = rest.rfind(':'); colon != std::string_view::npos) {
        const std::string_view tail = rest.substr(colon + 1);
        if (tail.find_first_of("/._") == std::string_view::npos) {
            path = rest.substr(0, colon);
            baud = tail;
        }
    }
    if (path.empty()) return failure(spec, "missing serial port path");
    if (baud == "auto") {
        out.autoBaud = true;
    } else {
        const auto rate = parseNumber(baud);
        if (!rate || *rate <= 0 || *rate > kMaxBaud) {
            return failure(spec, "bad baud rate '" + std::string(baud) +
                                     "' (expected a positive number or 'auto')");
        }
        out.baud = *rate;
    }
    out.path = std::string(path);
    return {out, {}};
}

// Splits "HOST:PORT" / "[v6]:PORT" / "PORT" into host (possibly empty) and port text.
bool splitHostPort(std::string_view text, std::string_view& host, std::string_view& port) {
    if (text.starts_with('[')) {
        const auto close = text.find(']');
        if (close == std::string_view::npos || close + 1 >= text.size() || text[close + 1] != ':') {
            return false;
        }
        host = text.substr(1, close - 1);
        port = text.substr(close + 2);
        // Brackets hold an IPv6 address (it has colons); anything else would not read back.
        return host.find(':') != std::string_view::npos && host.find('[') == std::string_view::npos;
    }
    const auto colon = text.rfind(':');
    if (colon == std::string_view::npos) {
        host = {};
        port = text;
        return true;
    }
    host = text.substr(0, colon);
    port = text.substr(colon + 1);
    return !host.empty() && host.find(':') == std::string_view::npos;
}

LinkSpecResult parseNetwork(std::string_view spec, std::string_view rest, LinkKind kind) {
    const char* name = kind == LinkKind::Tcp ? "TCP" : "UDP";
    std::string_view host, portText;
    if (!splitHostPort(rest, host, portText)) {
        return failure(spec, std::string("bad ") + name + " address (expected HOST:PORT)");
    }
    const auto port = parsePort(portText);
    // "tcp:127.0.0.1" / "udp:localhost": a host with its port left out, not a bad port.
    if (host.empty() && !port && !portText.empty() &&
        portText.find_first_not_of("0123456789") != std::string_view::npos) {
        return failure(spec, std::string("missing ") + name + " port after '" +
                                 std::string(portText) + "' (expected " +
                                 (kind == LinkKind::Tcp ? "tcp" : "udp") + ":HOST:PORT)");
    }
    if (kind == LinkKind::Tcp && host.empty()) {
        return failure(spec, "missing TCP host (expected tcp:HOST:PORT)");
    }
    if (!port) {
        return failure(spec, std::string("bad ") + name + " port '" + std::string(portText) +
                                 "' (expected 1..65535)");
    }
    LinkSpec out;
    out.kind = kind;
    out.host = std::string(host);
    out.port = *port;
    return {out, {}};
}

LinkSpecResult parseLossy(std::string_view spec, std::string_view rest) {
    const auto field = [&]() {
        const auto colon = rest.find(':');
        const std::string_view f = rest.substr(0, colon);
        rest = colon == std::string_view::npos ? std::string_view{} : rest.substr(colon + 1);
        return f;
    };
    const auto percent = parseNumber(field());
    if (!percent || *percent < 0 || *percent > 100)
        return failure(spec, "bad loss percentage (expected lossy:0..100[:SEED]:SPEC)");
    unsigned seed = 1;
    const std::string_view next = rest.substr(0, rest.find(':'));
    if (const auto n = parseNumber(next); n && !next.empty()) {
        if (*n < 0)
            return failure(spec, "bad loss seed (expected lossy:PCT:0.." +
                                     std::to_string(std::numeric_limits<int>::max()) + ":SPEC)");
        field();
        seed = unsigned(*n);
    }
    if (rest.empty()) return failure(spec, "missing the link to lose frames on (lossy:PCT:SPEC)");
    LinkSpecResult inner = parseLinkSpec(rest);
    if (!inner) return {std::nullopt, inner.error};
    if (inner.spec->lossPercent > 0) return failure(spec, "lossy: inside lossy:");
    inner.spec->lossPercent = *percent;
    inner.spec->lossSeed = *percent > 0 ? seed : 1;  // lossy:0 loses nothing: a plain link
    return inner;
}

}  // namespace

LinkSpecResult parseLinkSpec(std::string_view text) {
    if (text.empty()) return {std::nullopt, "empty link specification"};
    if (text.starts_with('/')) return parseSerial(text, text);
    const auto colon = text.find(':');
    if (colon == std::string_view::npos) {
        return failure(text, "missing link type (expected serial:, tcp:, udp: or replay:)");
    }
    const std::string_view scheme = text.substr(0, colon);
    const std::string_view rest = text.substr(colon + 1);
    if (scheme == "serial") return parseSerial(text, rest);
    if (scheme == "tcp") return parseNetwork(text, rest, LinkKind::Tcp);
    if (scheme == "udp") return parseNetwork(text, rest, LinkKind::Udp);
    if (scheme == "lossy") return parseLossy(text, rest);
    if (scheme == "replay") {
        if (rest.empty()) return failure(text, "missing log file (expected replay:PATH)");
        LinkSpec out;
        out.kind = LinkKind::Replay;
        out.path = std::string(rest);
        return {out, {}};
    }
    return failure(text, "unknown link type '" + std::string(scheme) +
                             "' (expected serial, tcp, udp or replay)");
}

std::string toString(const LinkSpec& spec) {
    if (spec.lossPercent > 0) {
        LinkSpec inner = spec;
        inner.lossPercent = 0;
        inner.lossSeed = 1;
        return "lossy:" + std::to_string(spec.lossPercent) + ":" + std::to_string(spec.lossSeed) +
               ":" + toString(inner);
    }
    auto hostPort = [&] {
        const bool v6 = spec.host.find(':') != std::string::npos;
        return (v6 ? "[" + spec.host + "]" : spec.host) + ":" + std::to_string(spec.port);
    };
    switch (spec.kind) {
        case LinkKind::Serial:
            return "serial:" + spec.path + ":" +
                   (spec.autoBaud ? std::string("auto") : std::to_string(spec.baud));
        case LinkKind::Tcp:
            return "tcp:" + hostPort();
        case LinkKind::Udp:
            return spec.host.empty() ? "udp:" + std::to_string(spec.port) : "udp:" + hostPort();
        case LinkKind::Replay:
            return "replay:" + spec.path;
    }
    return {};
}

}  // namespace imu::link
