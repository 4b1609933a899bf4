#pragma once
// Parameter blob storage: two copies (A/B slots, each half of the NVM region) with a versioned
// header, a sequence number and a CRC-32 written last. A save always overwrites the slot that
// does not hold the newest valid copy, so a write cut at any byte leaves the previous set intact;
// a load takes the newest copy whose CRC checks.
//
// Slot layout (little-endian):
//   0 magic "IMUP"  4 format version u16  6 payload version u16  8 length u16  10 reserved u16
//   12 sequence u32  16 payload[length]  16+length CRC-32 of bytes [0, 16+length)
#include <cstddef>
#include <cstdint>

#include "hal/nvm.hpp"
#include "storage/crc32.hpp"

namespace imu::fw::storage {

enum class StorageStatus : uint8_t {
    Ok,
    NoValidCopy,   // nothing stored, or both copies corrupt: use the defaults
    WrongVersion,  // a valid copy of another payload version (copied out; the app decides)
    TooLarge,      // the payload does not fit the slot, or the caller's buffer
    NvmError,      // the device failed during the operation
};

inline const char* describe(StorageStatus status) {
    switch (status) {
        case StorageStatus::Ok:
            return "ok";
        case StorageStatus::NoValidCopy:
            return "no valid copy";
        case StorageStatus::WrongVersion:
            return "wrong version";
        case StorageStatus::TooLarge:
            return "too large";
        case StorageStatus::NvmError:
            return "storage error";
    }
    return "?";
}

struct LoadResult {
    StorageStatus status{StorageStatus::NoValidCopy};
    uint16_t length{0};
    uint16_t payloadVersion{0};
    uint32_t sequence{0};
    uint8_t slot{0};
};

class ParamStorage {
  public:
    static constexpr uint32_t kMagic = 0x50554D49u;  // bytes 'I' 'M' 'U' 'P'
    static constexpr uint16_t kFormatVersion = 1;
    static constexpr size_t kHeaderSize = 16;
    static constexpr size_t kCrcSize = 4;

    ParamStorage(hal::Nvm& nvm, uint16_t payloadVersion)
        : nvm_(nvm), payloadVersion_(payloadVersion) {}

    size_t slotSize() const { return nvm_.size() / 2; }
    size_t capacity() const {
        const size_t room =
            slotSize() > kHeaderSize + kCrcSize ? slotSize() - kHeaderSize - kCrcSize : 0;
        return room < 0xFFFF ? room : 0xFFFF;
    }

    // Copies the newest valid payload into `out`.
    LoadResult load(uint8_t* out, size_t outCapacity) {
        const Newest newest = findNewest();
        LoadResult result;
        if (newest.error) {
            result.status = StorageStatus::NvmError;
            return result;
        }
        if (newest.slot < 0) return result;
        const SlotInfo& info = newest.info;
        result.length = info.length;
        result.payloadVersion = info.payloadVersion;
        result.sequence = info.sequence;
        result.slot = static_cast<uint8_t>(newest.slot);
        if (info.length > outCapacity) {
            result.status = StorageStatus::TooLarge;
            return result;
        }
        if (nvm_.read(slotOffset(newest.slot) + kHeaderSize, out, info.length) !=
            hal::NvmStatus::Ok) {
            result.status = StorageStatus::NvmError;
            return result;
        }
        result.status = info.payloadVersion == payloadVersion_ ? StorageStatus::Ok
                                                               : StorageStatus::WrongVersion;
        return result;
    }

    // Writes a new copy into the slot not holding the newest valid one.
    StorageStatus save(const uint8_t* payload, size_t length) {
        if (length > capacity()) return StorageStatus::TooLarge;
        const Newest newest = findNewest();
        if (newest.error) return StorageStatus::NvmError;
        const int target = newest.slot == 0 ? 1 : 0;
        const uint32_t sequence = newest.slot < 0 ? 1u : newest.info.sequence + 1u;

        uint8_t header[kHeaderSize] = {};
        putU32(header, kMagic);
        putU16(header + 4, kFormatVersion);
        putU16(header + 6, payloadVersion_);
        putU16(header + 8, static_cast<uint16_t>(length));
        putU32(header + 12, sequence);
        uint8_t crc[kCrcSize];
        putU32(crc, crc32(payload, length, crc32(header, kHeaderSize)));

        const size_t base = slotOffset(target);
        if (nvm_.erase(base, slotSize()) != hal::NvmStatus::Ok ||
            nvm_.write(base, header, kHeaderSize) != hal::NvmStatus::Ok ||
            nvm_.write(base + kHeaderSize, payload, length) != hal::NvmStatus::Ok ||
            nvm_.write(base + kHeaderSize + length, crc, kCrcSize) != hal::NvmStatus::Ok)
            return StorageStatus::NvmError;
        SlotInfo check;
        if (!readSlot(target, check) || !check.valid || check.sequence != sequence)
            return StorageStatus::NvmError;
        return StorageStatus::Ok;
    }

    // Erases both copies (the next load reports NoValidCopy).
    StorageStatus eraseAll() {
        return nvm_.erase(0, 2 * slotSize()) == hal::NvmStatus::Ok ? StorageStatus::Ok
                                                                   : StorageStatus::NvmError;
    }

  private:
    struct SlotInfo {
        bool valid{false};
        uint16_t payloadVersion{0};
        uint16_t length{0};
        uint32_t sequence{0};
    };
    struct Newest {
        int slot{-1};
        SlotInfo info{};
        bool error{false};
    };

    size_t slotOffset(int slot) const { return static_cast<size_t>(slot) * slotSize(); }

    // False only on an NVM error; `info.valid` says whether the copy checks.
    bool readSlot(int slot, SlotInfo& info) {
        info = SlotInfo{};
        const size_t base = slotOffset(slot);
        uint8_t header[kHeaderSize];
        if (nvm_.read(base, header, kHeaderSize) != hal::NvmStatus::Ok) return false;
        if (getU32(header) != kMagic || getU16(header + 4) != kFormatVersion) return true;
        const uint16_t length = getU16(header + 8);
        if (length > capacity()) return true;
        uint32_t crc = crc32(header, kHeaderSize);
        uint8_t chunk[32];
        for (size_t done = 0; done < length;) {
            const size_t n = length - done < sizeof chunk ? length - done : sizeof chunk;
            if (nvm_.read(base + kHeaderSize + done, chunk, n) != hal::NvmStatus::Ok) return false;
            crc = crc32(chunk, n, crc);
            done += n;
        }
        uint8_t stored[kCrcSize];
        if (nvm_.read(base + kHeaderSize + length, stored, kCrcSize) != hal::NvmStatus::Ok)
            return false;
        if (getU32(stored) != crc) return true;
        info.valid = true;
        info.payloadVersion = getU16(header + 6);
        info.length = length;
        info.sequence = getU32(header + 12);
        return true;
    }

    Newest findNewest() {
        Newest newest;
        for (int slot = 0; slot < 2; ++slot) {
            SlotInfo info;
            if (!readSlot(slot, info)) {
                newest.error = true;
                return newest;
            }
            if (!info.valid) continue;
            // Serial-number comparison, so the sequence may wrap.
            if (newest.slot < 0 || static_cast<int32_t>(info.sequence - newest.info.sequence) > 0) {
                newest.slot = slot;
                newest.info = info;
            }
        }
        return newest;
    }

    static void putU16(uint8_t* p, uint16_t v) {
        p[0] = static_cast<uint8_t>(v);
        p[1] = static_cast<uint8_t>(v >> 8);
    }
    static void putU32(uint8_t* p, uint32_t v) {
        for (int i = 0; i < 4; ++i) p[i] = static_cast<uint8_t>(v >> (8 * i));
    }
    static uint16_t getU16(const uint8_t* p) { return static_cast<uint16_t>(p[0] | (p[1] << 8)); }
    static uint32_t getU32(const uint8_t* p) {
        return static_cast<uint32_t>(p[0]) | static_cast<uint32_t>(p[1]) << 8 |
               static_cast<uint32_t>(p[2]) << 16 | static_cast<uint32_t>(p[3]) << 24;
    }

    hal::Nvm& nvm_;
    uint16_t payloadVersion_;
};

}  // namespace imu::fw::storage
