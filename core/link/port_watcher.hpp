#pragma once
// Hotplug: polls the serial port list (libserialport) plus user-given paths such as
// pseudo-terminal symlinks a few times a second and reports ports that appeared or vanished.
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <functional>
#include <mutex>
#include <set>
#include <string>
#include <thread>
#include <vector>

#include "link/serial_ports.hpp"

namespace imu::link {

class PortWatcher {
  public:
    using ChangeCallback = std::function<void(const std::vector<PortInfo>& added,
                                              const std::vector<PortInfo>& removed)>;
    using Lister = std::function<std::vector<PortInfo>()>;

    // The callback runs on the watcher thread. `lister` replaces listSerialPorts() (tests).
    explicit PortWatcher(ChangeCallback onChange,
                         std::chrono::milliseconds interval = std::chrono::milliseconds(250),
                         Lister lister = listSerialPorts);
    ~PortWatcher();
    PortWatcher(const PortWatcher&) = delete;
    PortWatcher& operator=(const PortWatcher&) = delete;

    // Paths to watch besides the listed ports (reported while they exist and are ttys).
    void watchPath(const std::string& path);
    void unwatchPath(const std::string& path);

    void start();  // the first poll reports every present port as added
    void stop();

    std::vector<PortInfo> ports() const;
    // One poll on the calling thread (start() not needed); returns true if something changed.
    bool pollOnce();

  private:
    void run();

    ChangeCallback onChange_;
    std::chrono::milliseconds interval_;
    Lister lister_;
    mutable std::mutex mutex_;
    std::condition_variable wake_;
    std::set<std::string> paths_;
    std::vector<PortInfo> current_;
    std::thread thread_;
    bool stop_{false};
};

}  // namespace imu::link
