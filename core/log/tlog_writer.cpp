#include "log/tlog_writer.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <ctime>
#include <filesystem>

#include "io/thread_name.hpp"
#include "log/tlog_format.hpp"

namespace imu::log {

std::string tlogFileName(std::chrono::system_clock::time_point when) {
    const std::time_t t = std::chrono::system_clock::to_time_t(when);
    std::tm tm{};
    ::localtime_r(&t, &tm);
    char name[40];
    std::strftime(name, sizeof name, "%Y-%m-%d_%H-%M-%S.tlog", &tm);
    return name;
}

std::uint64_t unixMicros() {
    return static_cast<std::uint64_t>(std::chrono::duration_cast<std::chrono::microseconds>(
                                          std::chrono::system_clock::now().time_since_epoch())
                                          .count());
}

TlogWriter::TlogWriter(TlogWriterOptions options) : options_(options) {}

TlogWriter::~TlogWriter() {
    close();
}

bool TlogWriter::open(const std::string& path) {
    close();
    int fd = -1;
    int error = 0;
    if (!options_.createOnFirstRecord) {
        fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
        error = fd < 0 ? errno : 0;
    } else {
        const std::filesystem::path parent = std::filesystem::path(path).parent_path();
        if (::access(parent.empty() ? "." : parent.c_str(), W_OK | X_OK) != 0) error = errno;
    }
    std::lock_guard lock(mutex_);
    if (error != 0) {
        stats_.lastError = "cannot create '" + path + "': " + std::strerror(error);
        ++stats_.writeErrors;
        return false;
    }
    fd_ = fd;
    open_ = true;
    path_ = path;
    stop_ = false;
    buffer_.clear();
    bufferedRecords_ = 0;
    thread_ = std::thread([this] { run(); });
    return true;
}

bool TlogWriter::openInFolder(const std::string& folder,
                              std::chrono::system_clock::time_point when) {
    std::error_code ec;
    std::filesystem::create_directories(folder, ec);
    if (ec) {
        std::lock_guard lock(mutex_);
        stats_.lastError = "cannot create folder '" + folder + "': " + ec.message();
        ++stats_.writeErrors;
        return false;
    }
    const std::string name = tlogFileName(when);
    const std::string stem = name.substr(0, name.size() - 5);
    std::filesystem::path path = std::filesystem::path(folder) / name;
    for (int i = 2; std::filesystem::exists(path, ec) && i < 1000; ++i)
        path = std::filesystem::path(folder) / (stem + "_" + std::to_string(i) + ".tlog");
    return open(path.string());
}

bool TlogWriter::isOpen() const {
    std::lock_guard lock(mutex_);
    return open_;
}

bool TlogWriter::created() const {
    std::lock_guard lock(mutex_);
    return fd_ >= 0;
}

std::string TlogWriter::path() const {
    std::lock_guard lock(mutex_);
    return path_;
}

void TlogWriter::write(std::uint64_t timeUs, std::span<const std::uint8_t> frame) {
    std::lock_guard lock(mutex_);
    if (!open_ || stop_ ||
        buffer_.size() + kTimestampLength + frame.size() > options_.maxBufferedBytes) {
        ++stats_.recordsDropped;
        return;
    }
    std::uint8_t ts[kTimestampLength];
    putTimestamp(timeUs, ts);
    buffer_.insert(buffer_.end(), ts, ts + kTimestampLength);
    buffer_.insert(buffer_.end(), frame.begin(), frame.end());
    ++bufferedRecords_;
    ++stats_.records;
}

void TlogWriter::flush() {
    std::unique_lock lock(mutex_);
    if (!open_) return;
    const std::uint64_t ticket = ++flushRequests_;
    wake_.notify_all();
    flushed_.wait(lock, [&] { return flushesDone_ >= ticket || !open_; });
}

void TlogWriter::close() {
    {
        std::lock_guard lock(mutex_);
        if (!open_) return;
        stop_ = true;
    }
    wake_.notify_all();
    if (thread_.joinable()) thread_.join();
    std::lock_guard lock(mutex_);
    if (fd_ >= 0) ::close(fd_);
    fd_ = -1;
    open_ = false;
    flushed_.notify_all();
}

TlogWriterStats TlogWriter::stats() const {
    std::lock_guard lock(mutex_);
    TlogWriterStats s = stats_;
    s.bufferedBytes = buffer_.size();
    return s;
}

std::string TlogWriter::lastError() const {
    std::lock_guard lock(mutex_);
    return stats_.lastError;
}

void TlogWriter::fail(const std::string& message) {
    std::lock_guard lock(mutex_);
    ++stats_.writeErrors;
    stats_.lastError = message;
}

void TlogWriter::writeOut(std::vector<std::uint8_t>& chunk, std::uint64_t records, bool sync) {
    if (fd_ < 0 && !chunk.empty()) {  // createOnFirstRecord: now there is something to keep
        const int fd = ::open(path_.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
        if (fd < 0) {
            fail("cannot create '" + path_ + "': " + std::strerror(errno));
            std::lock_guard lock(mutex_);
            stats_.recordsDropped += records;
            chunk.clear();
            return;
        }
        std::lock_guard lock(mutex_);
        fd_ = fd;
    }
    if (fd_ < 0) return;
    std::size_t done = 0;
    while (done < chunk.size()) {
        const ssize_t n = ::write(fd_, chunk.data() + done, chunk.size() - done);
        if (n < 0 && errno == EINTR) continue;
        if (n <= 0) {
            const int err = n < 0 ? errno : ENOSPC;
            fail("writing '" + path_ + "': " + std::strerror(err));
            std::lock_guard lock(mutex_);
            // Records partly written are lost too; the reader skips a cut record.
            const double lostFraction = double(chunk.size() - done) / double(chunk.size());
            stats_.recordsDropped +=
                static_cast<std::uint64_t>(double(records) * lostFraction + 0.999);
            stats_.bytesWritten += done;
            chunk.clear();
            return;
        }
        done += static_cast<std::size_t>(n);
    }
    if (sync && !chunk.empty() && ::fdatasync(fd_) != 0 && errno != EINVAL && errno != EROFS)
        fail("syncing '" + path_ + "': " + std::strerror(errno));
    std::lock_guard lock(mutex_);
    stats_.bytesWritten += done;
    ++stats_.flushes;
    chunk.clear();
}

void TlogWriter::run() {
    io::nameThisThread("imu-tlog");
    std::vector<std::uint8_t> chunk;
    std::unique_lock lock(mutex_);
    for (;;) {
        wake_.wait_for(lock, options_.flushInterval,
                       [&] { return stop_ || flushRequests_ > flushesDone_; });
        const bool stopping = stop_;
        const std::uint64_t ticket = flushRequests_;
        chunk.swap(buffer_);
        const std::uint64_t records = bufferedRecords_;
        bufferedRecords_ = 0;
        lock.unlock();
        writeOut(chunk, records, options_.syncToDisk);
        lock.lock();
        flushesDone_ = ticket;
        flushed_.notify_all();
        if (stopping) return;
    }
}

}  // namespace imu::log
