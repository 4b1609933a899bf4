#pragma once
// Per message id: how many arrived, the recent rate, and the last field values (the inspector).
// Field names are static strings (from the codec's field visitor), so recording never allocates
// once a message has been seen.
#include <cstdint>
#include <map>
#include <mutex>
#include <string>
#include <vector>

namespace imu::vehicle {

struct MessageField {
    const char* name = "";
    double value = 0;
};

struct MessageRecord {
    uint32_t id = 0;
    std::string name;
    unsigned long count = 0;
    double rateHz = 0;  // over the last rate window
    double lastTime = -1;
    std::vector<MessageField> fields;
};

class MessageStats {
  public:
    explicit MessageStats(double rateWindowS = 1.0) : rateWindowS_(rateWindowS) {}

    void record(uint32_t id, const char* name, double now, const MessageField* fields,
                std::size_t fieldCount);
    // Updates the rates to `now` (a message that stopped decays to 0) and copies every record.
    std::vector<MessageRecord> snapshot(double now) const;
    unsigned long total() const;

  private:
    struct Entry {
        MessageRecord record;
        double windowStart = 0;
        unsigned long windowCount = 0;
    };
    double rateWindowS_;
    mutable std::mutex mutex_;
    mutable std::map<uint32_t, Entry> entries_;
    unsigned long total_ = 0;
};

}  // namespace imu::vehicle
