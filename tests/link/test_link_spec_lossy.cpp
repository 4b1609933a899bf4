// Found by fuzz/fuzz_link_spec (the canonical text must parse back to the same spec):
// "lossy:0:7:tcp:..." kept seed 7 on a link that loses nothing, which toString() drops; a
// negative seed became a huge unsigned one that the parser then refused.
#include <gtest/gtest.h>

#include "link/link_spec.hpp"

using namespace imu::link;

TEST(LinkSpecLossy, ZeroPercentIsAPlainLinkAndRoundTrips) {
    const auto r = parseLinkSpec("lossy:0:7:tcp:127.0.0.1:5760");
    ASSERT_TRUE(r) << r.error;
    EXPECT_EQ(r.spec->lossPercent, 0);
    EXPECT_EQ(r.spec->lossSeed, 1u);
    EXPECT_EQ(*r.spec, *parseLinkSpec("tcp:127.0.0.1:5760").spec);
    const auto again = parseLinkSpec(toString(*r.spec));
    ASSERT_TRUE(again) << again.error;
    EXPECT_EQ(*again.spec, *r.spec);
}

TEST(LinkSpecLossy, SeedsRoundTripAndNegativeSeedsAreRefused) {
    const auto r = parseLinkSpec("lossy:5:2147483647:udp:14550");
    ASSERT_TRUE(r) << r.error;
    EXPECT_EQ(r.spec->lossSeed, 2147483647u);
    const auto again = parseLinkSpec(toString(*r.spec));
    ASSERT_TRUE(again) << again.error;
    EXPECT_EQ(*again.spec, *r.spec);
    const auto negative = parseLinkSpec("lossy:5:-3:udp:14550");
    ASSERT_FALSE(negative);
    EXPECT_NE(negative.error.find("bad loss seed"), std::string::npos) << negative.error;
}

// Also found by fuzz_link_spec: "[[;.]" was taken for a host that toString() writes unbracketed.
TEST(LinkSpecLossy, BracketsHoldOnlyIpv6Addresses) {
    EXPECT_FALSE(parseLinkSpec("tcp:[[;.]:5760"));
    EXPECT_FALSE(parseLinkSpec("tcp:[host]:5760"));
    const auto v6 = parseLinkSpec("tcp:[fe80::1%eth0]:5760");
    ASSERT_TRUE(v6) << v6.error;
    EXPECT_EQ(v6.spec->host, "fe80::1%eth0");
    const auto again = parseLinkSpec(toString(*v6.spec));
    ASSERT_TRUE(again) << again.error;
    EXPECT_EQ(*again.spec, *v6.spec);
}
