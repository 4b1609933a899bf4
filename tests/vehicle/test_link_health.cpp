// The connection state as the pilot reads it, from the transport state, the last failure and
// the heartbeat age (README "Connection states").
#include <gtest/gtest.h>

#include "vehicle/link_health.hpp"

using namespace imu;
using vehicle::classifyLink;
using vehicle::LinkObservation;
using VS = vehicle::LinkState;
using TS = link::LinkState;

TEST(LinkHealth, EachStateFromWhatTheLinkSaw) {
    EXPECT_EQ(classifyLink({TS::Closed, link::LinkFailure::None, {}}), VS::Disconnected);
    EXPECT_EQ(classifyLink({TS::Connecting, link::LinkFailure::None, {}}), VS::Connecting);
    EXPECT_EQ(classifyLink({TS::Connecting, link::LinkFailure::Refused, {}}), VS::Failed);
    EXPECT_EQ(classifyLink({TS::Connecting, link::LinkFailure::PermissionDenied, {}}), VS::Failed);
    EXPECT_EQ(classifyLink({TS::Lost, link::LinkFailure::Refused, 0.5}), VS::Reconnecting);
    EXPECT_EQ(classifyLink({TS::Open, link::LinkFailure::None, {}}), VS::NoData);
    EXPECT_EQ(classifyLink({TS::Open, link::LinkFailure::None, 0.2}), VS::Connected);
    EXPECT_EQ(classifyLink({TS::Open, link::LinkFailure::None, 3.0}), VS::Connected);
    EXPECT_EQ(classifyLink({TS::Open, link::LinkFailure::None, 3.05}), VS::CommunicationLost);
    EXPECT_STREQ(vehicle::toString(VS::CommunicationLost), "communication lost");
    EXPECT_STREQ(vehicle::toString(VS::NoData), "no data");
}
