#pragma once
// Writes a .tlog in the background. write() only appends the record to a memory buffer (a
// mutex and a copy); a writer thread hands the buffer to the kernel every flushInterval and
// fdatasync()s it, so a crash, a kill -9 or an unplug loses at most about one interval.
// Errors (disk full, folder gone) are counted and described, never thrown; while the buffer is
// full or the file unwritable, records are dropped and counted.
#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <mutex>
#include <span>
#include <string>
#include <thread>
#include <vector>

namespace imu::log {

struct TlogWriterOptions {
    std::chrono::milliseconds flushInterval{250};
    std::size_t maxBufferedBytes{8u << 20};  // records beyond this are dropped and counted
    bool syncToDisk{true};                   // fdatasync after each flush
    // The file is created by the first flush that has a record, so a link that never delivers
    // leaves no empty file behind (open() then only checks that the folder is writable).
    bool createOnFirstRecord{false};
};

struct TlogWriterStats {
    std::uint64_t records = 0;         // accepted by write()
    std::uint64_t bytesWritten = 0;    // handed to the kernel
    std::uint64_t recordsDropped = 0;  // buffer full, closed, or lost to a write error
    std::uint64_t writeErrors = 0;
    std::uint64_t flushes = 0;
    std::uint64_t bufferedBytes = 0;  // accepted, not yet handed to the writer thread
    std::string lastError;  // empty when none
};

// "2024-05-01_14-03-59.tlog" (local time).
std::string tlogFileName(std::chrono::system_clock::time_point when);
// Microseconds since the Unix epoch, now.
std::uint64_t unixMicros();

class TlogWriter {
  public:
    explicit TlogWriter(TlogWriterOptions options = {});
    ~TlogWriter();
    TlogWriter(const TlogWriter&) = delete;
    TlogWriter& operator=(const TlogWriter&) = delete;

    // Creates (truncates) `path`. False, with lastError set, when it cannot.
    bool open(const std::string& path);
    // Creates `folder` if needed and a file named by tlogFileName(when) in it ("_2", "_3"... when
    // that name exists).
    bool openInFolder(const std::string& folder, std::chrono::system_clock::time_point when =
                                                     std::chrono::system_clock::now());
    // Writes what is buffered, syncs and closes. Safe to call twice.
    void close();

    bool isOpen() const;   // accepting records
    bool created() const;  // the file exists (always, unless createOnFirstRecord and no record)
    std::string path() const;

    // Thread-safe; never waits for the disk.
    void write(std::uint64_t timeUs, std::span<const std::uint8_t> frame);
    // Hands everything buffered to the writer thread and waits until it is written and synced.
    void flush();

    TlogWriterStats stats() const;
    std::string lastError() const;

  private:
    void run();
    void writeOut(std::vector<std::uint8_t>& chunk, std::uint64_t records, bool sync);
    void fail(const std::string& message);

    TlogWriterOptions options_;
    mutable std::mutex mutex_;
    std::condition_variable wake_;
    std::condition_variable flushed_;
    std::vector<std::uint8_t> buffer_;
    std::uint64_t bufferedRecords_ = 0;
    std::uint64_t flushRequests_ = 0;
    std::uint64_t flushesDone_ = 0;
    bool stop_ = false;
    int fd_ = -1;
    bool open_ = false;
    std::string path_;
    TlogWriterStats stats_;
    std::thread thread_;
};

}  // namespace imu::log
