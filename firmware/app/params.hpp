#pragma once
// The firmware's parameter values (the table of names, ranges and defaults: param_table.hpp).
// Values are float (MAV_PARAM_TYPE_REAL32). Stored as (name, value) records so a firmware with
// a longer table still reads an older blob: unknown names are skipped, missing ones keep their
// default, out-of-range ones are counted and keep their default.
#include <cmath>
#include <cstddef>
#include <cstdint>

#include "app/param_table.hpp"

namespace imu::fw::app {

enum class SetResult : uint8_t { Ok, UnknownName, OutOfRange };

struct ParamLoadReport {
    uint16_t applied{0};
    uint16_t unknown{0};
    uint16_t outOfRange{0};
    bool malformed{false};
};

class Parameters {
  public:
    static constexpr size_t kRecordSize = kParamIdLength + 4;
    static constexpr size_t kBlobCapacity = 2 + kParamCount * kRecordSize;

    Parameters() { resetDefaults(); }

    void resetDefaults() {
        for (size_t i = 0; i < kParamCount; ++i) values_[i] = kParamTable[i].defaultValue;
    }

    float get(Param p) const { return values_[static_cast<size_t>(p)]; }
    float at(size_t index) const { return values_[index]; }
    static const char* name(size_t index) { return kParamTable[index].name; }

    static bool inRange(size_t index, float value) {
        return std::isfinite(value) && value >= kParamTable[index].min &&
               value <= kParamTable[index].max;
    }

    SetResult set(size_t index, float value) {
        if (index >= kParamCount) return SetResult::UnknownName;
        if (!inRange(index, value)) return SetResult::OutOfRange;
        values_[index] = value;
        return SetResult::Ok;
    }
    SetResult set(Param p, float value) { return set(static_cast<size_t>(p), value); }

    // Index of the parameter called `id` (MAVLink param_id: up to 16 chars, NUL-terminated only
    // when shorter), or -1.
    static int find(const char* id, size_t length = kParamIdLength) {
        for (size_t i = 0; i < kParamCount; ++i)
            if (sameId(kParamTable[i].name, id, length)) return static_cast<int>(i);
        return -1;
    }

    // [count u16][count x (name char[16], value f32 LE)]
    size_t serialize(uint8_t* out, size_t capacity) const {
        if (capacity < kBlobCapacity) return 0;
        out[0] = static_cast<uint8_t>(kParamCount);
        out[1] = static_cast<uint8_t>(kParamCount >> 8);
        uint8_t* p = out + 2;
        for (size_t i = 0; i < kParamCount; ++i) {
            const char* n = kParamTable[i].name;
            size_t k = 0;
            for (; k < kParamIdLength && n[k] != '\0'; ++k) p[k] = static_cast<uint8_t>(n[k]);
            for (; k < kParamIdLength; ++k) p[k] = 0;
            uint32_t bits = 0;
            __builtin_memcpy(&bits, &values_[i], 4);
            for (int b = 0; b < 4; ++b)
                p[kParamIdLength + b] = static_cast<uint8_t>(bits >> (8 * b));
            p += kRecordSize;
        }
        return kBlobCapacity;
    }

    ParamLoadReport deserialize(const uint8_t* in, size_t length) {
        ParamLoadReport report;
        if (length < 2) {
            report.malformed = true;
            return report;
        }
        const size_t count = static_cast<size_t>(in[0] | (in[1] << 8));
        if (2 + count * kRecordSize > length) {
            report.malformed = true;
            return report;
        }
        resetDefaults();
        const uint8_t* p = in + 2;
        for (size_t r = 0; r < count; ++r, p += kRecordSize) {
            const int index = find(reinterpret_cast<const char*>(p), kParamIdLength);
            uint32_t bits = 0;
            for (int b = 0; b < 4; ++b)
                bits |= static_cast<uint32_t>(p[kParamIdLength + b]) << (8 * b);
            float value = 0;
            __builtin_memcpy(&value, &bits, 4);
            if (index < 0) {
                ++report.unknown;
            } else if (set(static_cast<size_t>(index), value) != SetResult::Ok) {
                ++report.outOfRange;
            } else {
                ++report.applied;
            }
        }
        return report;
    }

  private:
    static bool sameId(const char* name, const char* id, size_t length) {
        size_t k = 0;
        for (; k < length; ++k) {
            if (name[k] != id[k]) return false;
            if (name[k] == '\0') return true;
        }
        return name[k] == '\0';
    }

    float values_[kParamCount];
};

}  // namespace imu::fw::app
