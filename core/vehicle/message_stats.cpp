#include "vehicle/message_stats.hpp"

namespace imu::vehicle {

void MessageStats::record(uint32_t id, const char* name, double now, const MessageField* fields,
                          std::size_t fieldCount) {
    std::lock_guard lock(mutex_);
    auto [it, inserted] = entries_.try_emplace(id);
    Entry& e = it->second;
    if (inserted) {
        e.record.id = id;
        e.record.name = name;
        e.windowStart = now;
    }
    ++e.record.count;
    ++e.windowCount;
    ++total_;
    e.record.lastTime = now;
    e.record.fields.assign(fields, fields + fieldCount);
    const double elapsed = now - e.windowStart;
    if (elapsed >= rateWindowS_) {
        e.record.rateHz = e.windowCount / elapsed;
        e.windowStart = now;
        e.windowCount = 0;
    }
}

std::vector<MessageRecord> MessageStats::snapshot(double now) const {
    std::lock_guard lock(mutex_);
    std::vector<MessageRecord> out;
    out.reserve(entries_.size());
    for (auto& [id, e] : entries_) {
        // Nothing for two windows: the message stopped.
        if (now - e.record.lastTime > 2 * rateWindowS_) e.record.rateHz = 0;
        out.push_back(e.record);
    }
    return out;
}

unsigned long MessageStats::total() const {
    std::lock_guard lock(mutex_);
    return total_;
}

}  // namespace imu::vehicle
