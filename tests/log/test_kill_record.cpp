// kill -9 during recording loses at most a second: a child process records a stream, is
// SIGKILLed, and the file is checked.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <thread>

#include "log/tlog_reader.hpp"
#include "log/tlog_writer.hpp"
#include "log_test_util.hpp"
#include "protocol/encoder.hpp"
#include "protocol/msg_sensor.hpp"

namespace {

using namespace imu::log;

[[noreturn]] void recordUntilKilled(const std::string& path) {
    TlogWriter writer;
    if (!writer.open(path)) ::_exit(2);
    imu::mavlink::Encoder encoder(1, 1);
    std::uint8_t frame[imu::mavlink::kMaxFrameLength];
    imu::mavlink::msg::RawImu raw;
    for (int i = 0; i < 3000; ++i) {  // 30 s at most
        raw.timeUsec = static_cast<std::uint64_t>(i);
        const std::size_t n = encoder.encode(raw, frame);
        writer.write(unixMicros(), {frame, n});
        std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    ::_exit(0);
}

TEST(TlogKill, SigkillLosesAtMostOneSecond) {
    imu::test::TempDir dir;
    const std::string path = dir.file("killed.tlog");
    const pid_t pid = ::fork();
    ASSERT_GE(pid, 0);
    if (pid == 0) recordUntilKilled(path);
    std::this_thread::sleep_for(std::chrono::milliseconds(2500));
    const std::uint64_t killedAtUs = unixMicros();
    ASSERT_EQ(::kill(pid, SIGKILL), 0);
    int status = 0;
    ASSERT_EQ(::waitpid(pid, &status, 0), pid);
    ASSERT_TRUE(WIFSIGNALED(status));

    std::string error;
    const auto file = TlogFile::open(path, error);
    ASSERT_TRUE(file) << error;
    ASSERT_GT(file->size(), 0u);
    const double lostS = double(killedAtUs - file->endUs()) * 1e-6;
    std::printf("killed after 2.5 s: %zu records on disk, last %.3f s before the kill, %s\n",
                file->size(), lostS, file->report().summary().c_str());
    EXPECT_LT(lostS, 1.0);
    EXPECT_GT(file->size(), 100u);
    // Only whole records precede a possible cut tail.
    EXPECT_EQ(file->report().bytesSkipped, file->report().truncatedTailBytes);
}

}  // namespace
