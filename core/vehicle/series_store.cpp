#include "vehicle/series_store.hpp"

#include <algorithm>

namespace imu::vehicle {

SeriesStore::SeriesStore(std::size_t capacityPerSeries) : capacity_(capacityPerSeries) {}

SeriesBuffer& SeriesStore::bufferLocked(const std::string& name) {
    auto it = buffers_.find(name);
    if (it == buffers_.end()) it = buffers_.emplace(name, SeriesBuffer(capacity_)).first;
    return it->second;
}

void SeriesStore::append(const std::string& name, double t, double value) {
    std::lock_guard lock(mutex_);
    bufferLocked(name).append(t, value);
    newest_ = std::max(newest_, t);
}

void SeriesStore::append(const char* const* names, const double* values, std::size_t n, double t) {
    std::lock_guard lock(mutex_);
    for (std::size_t i = 0; i < n; ++i) {
        auto it = buffers_.find(std::string_view(names[i]));
        if (it == buffers_.end()) it = buffers_.emplace(names[i], SeriesBuffer(capacity_)).first;
        it->second.append(t, values[i]);
    }
    newest_ = std::max(newest_, t);
}

bool SeriesStore::copyWindow(const std::string& name, double t0, double t1, std::size_t maxPoints,
                             std::vector<SeriesPoint>& out) const {
    std::lock_guard lock(mutex_);
    const auto it = buffers_.find(name);
    if (it == buffers_.end()) return false;
    it->second.copyWindow(t0, t1, maxPoints, out);
    return true;
}

double SeriesStore::newestTime() const {
    std::lock_guard lock(mutex_);
    return newest_;
}

std::size_t SeriesStore::size(const std::string& name) const {
    std::lock_guard lock(mutex_);
    const auto it = buffers_.find(name);
    return it == buffers_.end() ? 0 : it->second.size();
}

std::vector<std::string> SeriesStore::names() const {
    std::lock_guard lock(mutex_);
    std::vector<std::string> out;
    for (const auto& [name, buffer] : buffers_) out.push_back(name);
    return out;
}

void SeriesStore::clear() {
    std::lock_guard lock(mutex_);
    buffers_.clear();
    newest_ = 0;
}

}  // namespace imu::vehicle
