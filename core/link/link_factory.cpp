#include "link/link_factory.hpp"

#include "link/lossy_link.hpp"
#include "link/replay_link.hpp"
#include "link/serial_link.hpp"
#include "link/tcp_link.hpp"
#include "link/udp_link.hpp"

namespace imu::link {

std::unique_ptr<Link> makeLink(const LinkSpec& spec) {
    if (spec.lossPercent > 0) {
        LinkSpec inner = spec;
        inner.lossPercent = 0;
        return std::make_unique<LossyLink>(makeLink(inner), spec.lossPercent, spec.lossSeed);
    }
    switch (spec.kind) {
        case LinkKind::Serial:
            return std::make_unique<SerialLink>(spec.path, spec.autoBaud ? 115200 : spec.baud);
        case LinkKind::Tcp:
            return std::make_unique<TcpLink>(spec.host, spec.port);
        case LinkKind::Udp:
            return std::make_unique<UdpLink>(spec.host, spec.port);
        case LinkKind::Replay:
            return std::make_unique<ReplayLink>(spec.path);
    }
    return nullptr;
}

}  // namespace imu::link
