#include "link/port_watcher.hpp"
#include "io/thread_name.hpp"

#include <algorithm>
#include <map>

namespace imu::link {

PortWatcher::PortWatcher(ChangeCallback onChange, std::chrono::milliseconds interval, Lister lister)
    : onChange_(std::move(onChange)), interval_(interval), lister_(std::move(lister)) {}

PortWatcher::~PortWatcher() {
    stop();
}

void PortWatcher::watchPath(const std::string& path) {
    std::lock_guard lock(mutex_);
    paths_.insert(path);
}

void PortWatcher::unwatchPath(const std::string& path) {
    std::lock_guard lock(mutex_);
    paths_.erase(path);
}

std::vector<PortInfo> PortWatcher::ports() const {
    std::lock_guard lock(mutex_);
    return current_;
}

bool PortWatcher::pollOnce() {
    std::vector<PortInfo> found = lister_ ? lister_() : std::vector<PortInfo>{};
    std::set<std::string> paths;
    {
        std::lock_guard lock(mutex_);
        paths = paths_;
    }
    for (const auto& path : paths) {
        const bool listed = std::any_of(found.begin(), found.end(),
                                        [&](const PortInfo& p) { return p.name == path; });
        if (listed) continue;
        if (auto info = describePort(path)) found.push_back(*info);
    }
    std::sort(found.begin(), found.end(),
              [](const PortInfo& a, const PortInfo& b) { return a.name < b.name; });

    std::vector<PortInfo> added, removed;
    {
        std::lock_guard lock(mutex_);
        std::map<std::string, const PortInfo*> before;
        for (const auto& p : current_) before[p.name] = &p;
        std::map<std::string, const PortInfo*> after;
        for (const auto& p : found) after[p.name] = &p;
        for (const auto& [name, p] : after) {
            // A port whose identity changed under the same name counts as removed and re-added.
            const auto it = before.find(name);
            if (it == before.end() || !(*it->second == *p)) {
                added.push_back(*p);
                if (it != before.end()) removed.push_back(*it->second);
            }
        }
        for (const auto& [name, p] : before) {
            if (!after.contains(name)) removed.push_back(*p);
        }
        current_ = std::move(found);
    }
    if ((added.empty() && removed.empty())) return false;
    if (onChange_) onChange_(added, removed);
    return true;
}

void PortWatcher::start() {
    std::lock_guard lock(mutex_);
    if (thread_.joinable()) return;
    stop_ = false;
    thread_ = std::thread([this] { run(); });
}

void PortWatcher::stop() {
    {
        std::lock_guard lock(mutex_);
        stop_ = true;
    }
    wake_.notify_all();
    if (thread_.joinable()) thread_.join();
}

void PortWatcher::run() {
    io::nameThisThread("imu-ports");
    for (;;) {
        pollOnce();
        std::unique_lock lock(mutex_);
        if (wake_.wait_for(lock, interval_, [&] { return stop_; })) return;
    }
}

}  // namespace imu::link
