#pragma once
// Generic access to any known message of a frame, for message inspectors and exporters:
// name, unit and value of every field without per-message code.
#include <string_view>
#include <tuple>

#include "protocol/field.hpp"
#include "protocol/frame.hpp"
#include "protocol/registry.hpp"

namespace imu::mavlink {

// Calls visitor(const FieldValue&) for each field of the frame's message; returns false (and
// calls nothing) if the frame is unverified or its message is not in AllMessages.
template <typename Visitor>
bool visitFrameFields(const Frame& frame, Visitor&& visitor) {
    if (!frame.verified()) return false;
    bool found = false;
    std::apply(
        [&](auto... prototypes) {
            ((found = found ||
                      [&](auto prototype) {
                          using M = decltype(prototype);
                          if (frame.msgid != M::id) return false;
                          visitFields(M::decode(frame.payload()), visitor);
                          return true;
                      }(prototypes)),
             ...);
        },
        AllMessages{});
    return found;
}

// Calls fn(const M&) with the frame's decoded message; returns false if it is not a known one.
template <typename Fn>
bool visitMessage(const Frame& frame, Fn&& fn) {
    if (!frame.verified()) return false;
    bool found = false;
    std::apply(
        [&](auto... prototypes) {
            ((found = found ||
                      [&](auto prototype) {
                          using M = decltype(prototype);
                          if (frame.msgid != M::id) return false;
                          fn(M::decode(frame.payload()));
                          return true;
                      }(prototypes)),
             ...);
        },
        AllMessages{});
    return found;
}

}  // namespace imu::mavlink
