#pragma once
// The messages this project knows, and a compile-time table of what the parser needs per id
// (CRC_EXTRA, payload lengths, name), derived from the message definitions.
#include <algorithm>
#include <array>
#include <cstdint>
#include <span>
#include <string_view>
#include <tuple>

#include "protocol/msg_attitude.hpp"
#include "protocol/msg_command.hpp"
#include "protocol/msg_mag_cal.hpp"
#include "protocol/msg_param.hpp"
#include "protocol/msg_sensor.hpp"
#include "protocol/msg_system.hpp"

namespace imu::mavlink {

// Every message type, in id order.
using AllMessages =
    std::tuple<msg::Heartbeat, msg::SysStatus, msg::ParamRequestRead, msg::ParamRequestList,
               msg::ParamValue, msg::ParamSet, msg::GpsRawInt, msg::ScaledImu, msg::RawImu,
               msg::Attitude, msg::AttitudeQuaternion, msg::CommandLong, msg::CommandAck,
               msg::HighresImu, msg::Timesync, msg::MagCalProgress, msg::MagCalReport,
               msg::NamedValueInt, msg::Statustext>;

struct MessageInfo {
    std::uint32_t id;
    std::string_view name;
    std::uint8_t crcExtra;
    std::uint8_t minLength;
    std::uint8_t maxLength;
};

// A table sorted by id; the parser can be given another one (e.g. with more dialect messages).
using MessageTable = std::span<const MessageInfo>;

template <typename M>
constexpr MessageInfo messageInfo() {
    return {M::id, M::name, M::crcExtra, M::minLength, M::maxLength};
}

namespace detail {
template <typename... M>
constexpr std::array<MessageInfo, sizeof...(M)> makeMessageTable(std::tuple<M...>*) {
    return {messageInfo<M>()...};
}
}  // namespace detail

inline constexpr auto kMessageInfos = detail::makeMessageTable(static_cast<AllMessages*>(nullptr));

constexpr bool isSortedUniqueById(MessageTable table) {
    for (std::size_t i = 1; i < table.size(); ++i) {
        if (table[i - 1].id >= table[i].id) return false;
    }
    return true;
}
static_assert(isSortedUniqueById(kMessageInfos), "AllMessages must be listed in id order");

inline constexpr MessageTable kMessageTable{kMessageInfos};

constexpr const MessageInfo* findMessage(std::uint32_t id, MessageTable table = kMessageTable) {
    const auto it =
        std::lower_bound(table.begin(), table.end(), id,
                         [](const MessageInfo& m, std::uint32_t v) { return m.id < v; });
    return (it != table.end() && it->id == id) ? &*it : nullptr;
}

constexpr std::string_view messageName(std::uint32_t id) {
    const MessageInfo* info = findMessage(id);
    return info ? info->name : std::string_view{};
}

}  // namespace imu::mavlink
