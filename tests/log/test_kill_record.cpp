// kill -9 during recording loses at most a second: a child process records a stream, is
// SIGKILLed, and the file is checked.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/mman.h>
#include <sys/wait.h>
#include <unistd.h>

#include <atomic>
#include <new>
#include <thread>

#include "log/tlog_reader.hpp"
#include "log/tlog_writer.hpp"
#include "log_test_util.hpp"
#include "protocol/encoder.hpp"
#include "protocol/msg_sensor.hpp"

namespace {

using namespace imu::log;

// The child writes the time of the last record it handed to the writer here, so the loss is
// measured against what was recorded, not against how fast a loaded machine ran the child.
std::atomic<std::uint64_t>* sharedLastHandedUs() {
    void* p = ::mmap(nullptr, sizeof(std::atomic<std::uint64_t>), PROT_READ | PROT_WRITE,
                     MAP_SHARED | MAP_ANONYMOUS, -1, 0);
    return p == MAP_FAILED ? nullptr : new (p) std::atomic<std::uint64_t>(0);
}

[[noreturn]] void recordUntilKilled(const std::string& path,
                                    std::atomic<std::uint64_t>* lastHandedUs) {
    TlogWriter writer;
    if (!writer.open(path)) ::_exit(2);
    imu::mavlink::Encoder encoder(1, 1);
    std::uint8_t frame[imu::mavlink::kMaxFrameLength];
    imu::mavlink::msg::RawImu raw;
    for (int i = 0; i < 3000; ++i) {  // 30 s at most
        raw.timeUsec = static_cast<std::uint64_t>(i);
        const std::size_t n = encoder.encode(raw, frame);
        const std::uint64_t now = unixMicros();
        writer.write(now, {frame, n});
        lastHandedUs->store(now);
        std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    ::_exit(0);
}

TEST(TlogKill, SigkillLosesAtMostOneSecond) {
    imu::test::TempDir dir;
    const std::string path = dir.file("killed.tlog");
    auto* lastHandedUs = sharedLastHandedUs();
    ASSERT_NE(lastHandedUs, nullptr);
    const pid_t pid = ::fork();
    ASSERT_GE(pid, 0);
    if (pid == 0) recordUntilKilled(path, lastHandedUs);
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
    const double lostS = double(lastHandedUs->load() - file->endUs()) * 1e-6;
    std::printf(
        "killed after 2.5 s: %zu records on disk, %.3f s of records lost (last on disk "
        "%.3f s before the kill), %s\n",
        file->size(), lostS, double(killedAtUs - file->endUs()) * 1e-6,
        file->report().summary().c_str());
    EXPECT_LT(lostS, 1.0);
    EXPECT_GT(file->size(), 20u);
    // Only whole records precede a possible cut tail.
    EXPECT_EQ(file->report().bytesSkipped, file->report().truncatedTailBytes);
}

}  // namespace
