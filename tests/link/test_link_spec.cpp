#include <gtest/gtest.h>

#include "link/link_spec.hpp"

using namespace imu::link;

TEST(LinkSpec, SerialWithBaud) {
    const auto r = parseLinkSpec("serial:/dev/ttyUSB0:921600");
    ASSERT_TRUE(r) << r.error;
    EXPECT_EQ(r.spec->kind, LinkKind::Serial);
    EXPECT_EQ(r.spec->path, "/dev/ttyUSB0");
    EXPECT_EQ(r.spec->baud, 921600);
    EXPECT_FALSE(r.spec->autoBaud);
}

TEST(LinkSpec, SerialAutoAndDefaultAuto) {
    for (const char* text : {"serial:/dev/ttyUSB0:auto", "serial:/dev/ttyUSB0", "/dev/ttyUSB0"}) {
        const auto r = parseLinkSpec(text);
        ASSERT_TRUE(r) << text << ": " << r.error;
        EXPECT_EQ(r.spec->path, "/dev/ttyUSB0") << text;
        EXPECT_TRUE(r.spec->autoBaud) << text;
    }
    const auto bare = parseLinkSpec("/tmp/imu.pty:115200");
    ASSERT_TRUE(bare);
    EXPECT_EQ(bare.spec->path, "/tmp/imu.pty");
    EXPECT_EQ(bare.spec->baud, 115200);
}

TEST(LinkSpec, SerialPathWithColons) {
    const std::string path = "/dev/serial/by-path/pci-0000:00:14.0-usb-0:2:1.0-port0";
    auto r = parseLinkSpec("serial:" + path);
    ASSERT_TRUE(r) << r.error;
    EXPECT_EQ(r.spec->path, path);
    EXPECT_TRUE(r.spec->autoBaud);
    r = parseLinkSpec("serial:" + path + ":57600");
    ASSERT_TRUE(r) << r.error;
    EXPECT_EQ(r.spec->path, path);
    EXPECT_EQ(r.spec->baud, 57600);
}

TEST(LinkSpec, TcpAndUdp) {
    auto r = parseLinkSpec("tcp:localhost:5760");
    ASSERT_TRUE(r) << r.error;
    EXPECT_EQ(r.spec->kind, LinkKind::Tcp);
    EXPECT_EQ(r.spec->host, "localhost");
    EXPECT_EQ(r.spec->port, 5760);

    r = parseLinkSpec("tcp:[::1]:5760");
    ASSERT_TRUE(r) << r.error;
    EXPECT_EQ(r.spec->host, "::1");

    r = parseLinkSpec("udp:14550");
    ASSERT_TRUE(r) << r.error;
    EXPECT_EQ(r.spec->kind, LinkKind::Udp);
    EXPECT_TRUE(r.spec->host.empty());
    EXPECT_EQ(r.spec->port, 14550);

    r = parseLinkSpec("udp:192.168.1.20:14550");
    ASSERT_TRUE(r) << r.error;
    EXPECT_EQ(r.spec->host, "192.168.1.20");
    EXPECT_EQ(r.spec->port, 14550);
}

TEST(LinkSpec, RoundTrip) {
    for (const char* text :
         {"serial:/dev/ttyUSB0:921600", "serial:/dev/ttyACM0:auto", "tcp:127.0.0.1:5760",
          "tcp:[::1]:5760", "udp:14550", "udp:10.0.0.1:14550", "replay:/tmp/run.tlog",
          "replay:/logs/a:b.tlog"}) {
        const auto r = parseLinkSpec(text);
        ASSERT_TRUE(r) << text << ": " << r.error;
        EXPECT_EQ(toString(*r.spec), text);
        EXPECT_EQ(parseLinkSpec(toString(*r.spec)).spec, r.spec);
    }
}

TEST(LinkSpec, BadInputsGiveClearErrors) {
    struct Case {
        const char* text;
        const char* mentions;
    };
    for (const Case& c :
         {Case{"", "empty"}, Case{"ttyUSB0", "missing link type"},
          Case{"bluetooth:00:11", "unknown link type 'bluetooth'"},
          Case{"serial:", "missing serial port path"},
          Case{"serial::115200", "missing serial port path"},
          Case{"serial:/dev/ttyUSB0:fast", "bad baud rate 'fast'"},
          Case{"serial:/dev/ttyUSB0:-5", "bad baud rate"},
          Case{"serial:/dev/ttyUSB0:0", "bad baud rate '0'"}, Case{"tcp:5760", "missing TCP host"},
          Case{"tcp:host:", "bad TCP port ''"}, Case{"tcp:host:70000", "bad TCP port '70000'"},
          Case{"tcp:host:abc", "bad TCP port 'abc'"}, Case{"tcp:[::1]5760", "bad TCP address"},
          Case{"udp:0", "bad UDP port '0'"}, Case{"udp:host:x", "bad UDP port 'x'"},
          Case{"replay:", "missing log file"}}) {
        const auto r = parseLinkSpec(c.text);
        EXPECT_FALSE(r) << c.text;
        EXPECT_NE(r.error.find(c.mentions), std::string::npos)
            << c.text << " -> " << r.error << " (expected to mention " << c.mentions << ")";
        if (*c.text) {
            EXPECT_NE(r.error.find(c.text), std::string::npos) << r.error;
        }
    }
}
