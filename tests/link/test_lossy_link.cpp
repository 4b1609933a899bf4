// The lossy: link the wizard tests run over: whole MAVLink frames are dropped at the given rate,
// the rest arrive intact and in order, frames split across reads are reassembled, the same seed
// drops the same frames.
#include <gtest/gtest.h>

#include <cstdio>
#include <vector>

#include "link/link_factory.hpp"
#include "link/link_spec.hpp"
#include "link/lossy_link.hpp"

namespace imu::link {
namespace {

std::vector<std::uint8_t> frames(int n) {
    std::vector<std::uint8_t> out;
    for (int i = 0; i < n; ++i) {
        // A v2 header with a payload of i % 40 bytes, then its payload and checksum bytes.
        const std::uint8_t len = std::uint8_t(i % 40);
        const std::uint8_t head[10] = {0xFD, len, 0, 0, std::uint8_t(i), 1, 1, 0, 0, 0};
        out.insert(out.end(), head, head + 10);
        for (int k = 0; k < len + 2; ++k) out.push_back(std::uint8_t(i));
    }
    return out;
}

TEST(LossyLink, DropsWholeFramesAtTheRateAndKeepsTheRestIntact) {
    const std::vector<std::uint8_t> in = frames(5000);
    FrameDropper dropper(0.2, 7);
    std::vector<std::uint8_t> out;
    // Odd chunk sizes: frames split across feeds.
    for (std::size_t at = 0; at < in.size(); at += 37)
        dropper.feed(std::span(in).subspan(at, std::min<std::size_t>(37, in.size() - at)), out);
    EXPECT_EQ(dropper.framesSeen(), 5000u);
    const double rate = double(dropper.framesDropped()) / 5000;
    std::printf("dropped %llu of 5000 frames (%.1f %%)\n",
                static_cast<unsigned long long>(dropper.framesDropped()), rate * 100);
    EXPECT_NEAR(rate, 0.2, 0.02);
    // What came through is a sequence of complete frames whose bytes all carry their index.
    std::size_t at = 0, kept = 0;
    int lastIndex = -1;
    while (at < out.size()) {
        ASSERT_EQ(out[at], 0xFD);
        const std::size_t len = std::size_t(12) + out[at + 1];
        ASSERT_LE(at + len, out.size());
        const int index = out[at + 4];
        for (std::size_t k = 10; k < len; ++k) ASSERT_EQ(out[at + k], std::uint8_t(index));
        EXPECT_NE(index, lastIndex);
        lastIndex = index;
        at += len;
        ++kept;
    }
    EXPECT_EQ(kept + dropper.framesDropped(), 5000u);

    FrameDropper again(0.2, 7);
    std::vector<std::uint8_t> out2;
    again.feed(in, out2);
    EXPECT_EQ(out2, out);
}

TEST(LossyLink, NothingIsLostAtZeroPercent) {
    const std::vector<std::uint8_t> in = frames(300);
    FrameDropper dropper(0.0, 1);
    std::vector<std::uint8_t> out;
    dropper.feed(in, out);
    EXPECT_EQ(out, in);
}

TEST(LossyLink, SpecWrapsAnyOtherLink) {
    const auto a = parseLinkSpec("lossy:20:tcp:127.0.0.1:5760");
    ASSERT_TRUE(a) << a.error;
    EXPECT_EQ(a.spec->kind, LinkKind::Tcp);
    EXPECT_EQ(a.spec->port, 5760);
    EXPECT_EQ(a.spec->lossPercent, 20);
    EXPECT_EQ(a.spec->lossSeed, 1u);
    EXPECT_EQ(toString(*a.spec), "lossy:20:1:tcp:127.0.0.1:5760");
    EXPECT_EQ(parseLinkSpec(toString(*a.spec)).spec, a.spec);

    const auto b = parseLinkSpec("lossy:5:42:serial:/dev/ttyUSB0:921600");
    ASSERT_TRUE(b) << b.error;
    EXPECT_EQ(b.spec->lossSeed, 42u);
    EXPECT_EQ(b.spec->baud, 921600);
    auto link = makeLink(*b.spec);
    ASSERT_TRUE(link);
    EXPECT_NE(link->describe().find("losing 5 %"), std::string::npos) << link->describe();

    for (const char* bad : {"lossy:", "lossy:120:tcp:h:1", "lossy:x:tcp:h:1", "lossy:20",
                            "lossy:20:lossy:5:tcp:h:1", "lossy:20:tcp:h:0"}) {
        const auto r = parseLinkSpec(bad);
        EXPECT_FALSE(r) << bad;
        std::printf("%s -> %s\n", bad, r.error.c_str());
    }
}

}  // namespace
}  // namespace imu::link
