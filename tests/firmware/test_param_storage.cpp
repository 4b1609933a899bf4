// Parameter storage: A/B copies with CRC-32, interrupted at every byte of a save.
#include <gtest/gtest.h>

#include <unistd.h>
#include <cstdio>

#include <filesystem>
#include <vector>

#include "port/host/file_nvm.hpp"
#include "port/host/ram_nvm.hpp"
#include "storage/crc32.hpp"
#include "storage/param_storage.hpp"

namespace {

using namespace imu::fw;
using storage::ParamStorage;
using storage::StorageStatus;

std::vector<uint8_t> makeSet(uint8_t seed, size_t length) {
    std::vector<uint8_t> set(length);
    for (size_t i = 0; i < length; ++i) set[i] = static_cast<uint8_t>(seed * 31 + i * 7);
    return set;
}

std::vector<uint8_t> loadSet(ParamStorage& store, StorageStatus& status) {
    std::vector<uint8_t> out(store.capacity());
    const auto result = store.load(out.data(), out.size());
    status = result.status;
    out.resize(result.status == StorageStatus::Ok ? result.length : 0);
    return out;
}

TEST(Crc32, CheckValue) {
    const uint8_t text[] = {'1', '2', '3', '4', '5', '6', '7', '8', '9'};
    EXPECT_EQ(storage::crc32(text, sizeof text), 0xCBF43926u);
    EXPECT_EQ(storage::crc32(text + 4, 5, storage::crc32(text, 4)), 0xCBF43926u);
}

TEST(ParamStorage, EmptyReportsNoValidCopy) {
    host::RamNvm nvm(256);
    ParamStorage store(nvm, 3);
    StorageStatus status;
    loadSet(store, status);
    EXPECT_EQ(status, StorageStatus::NoValidCopy);
}

TEST(ParamStorage, RoundTripsAndAlternatesSlots) {
    host::RamNvm nvm(256);
    ParamStorage store(nvm, 3);
    StorageStatus status;
    for (uint8_t i = 1; i <= 5; ++i) {
        const auto set = makeSet(i, 40 + i);
        ASSERT_EQ(store.save(set.data(), set.size()), StorageStatus::Ok);
        EXPECT_EQ(loadSet(store, status), set);
        EXPECT_EQ(status, StorageStatus::Ok);
        std::vector<uint8_t> out(200);
        const auto result = store.load(out.data(), out.size());
        EXPECT_EQ(result.sequence, i);
        EXPECT_EQ(result.slot, (i - 1) % 2);
    }
}

TEST(ParamStorage, RejectsTooLargeAndReportsWrongVersion) {
    host::RamNvm nvm(128);
    ParamStorage store(nvm, 3);
    const auto big = makeSet(1, store.capacity() + 1);
    EXPECT_EQ(store.save(big.data(), big.size()), StorageStatus::TooLarge);
    const auto set = makeSet(2, 10);
    ASSERT_EQ(store.save(set.data(), set.size()), StorageStatus::Ok);
    ParamStorage newer(nvm, 4);
    uint8_t out[64];
    const auto result = newer.load(out, sizeof out);
    EXPECT_EQ(result.status, StorageStatus::WrongVersion);
    EXPECT_EQ(result.payloadVersion, 3);
    uint8_t tiny[4];
    EXPECT_EQ(store.load(tiny, sizeof tiny).status, StorageStatus::TooLarge);
}

TEST(ParamStorage, CorruptNewestCopyFallsBackToTheOther) {
    host::RamNvm nvm(256);
    ParamStorage store(nvm, 1);
    const auto a = makeSet(1, 30), b = makeSet(2, 30);
    ASSERT_EQ(store.save(a.data(), a.size()), StorageStatus::Ok);
    ASSERT_EQ(store.save(b.data(), b.size()), StorageStatus::Ok);  // slot 1
    nvm.raw()[128 + 16 + 5] ^= 0x01;                               // one bit flipped in slot 1
    StorageStatus status;
    EXPECT_EQ(loadSet(store, status), a);
    nvm.raw()[16 + 3] ^= 0x80;  // and slot 0
    loadSet(store, status);
    EXPECT_EQ(status, StorageStatus::NoValidCopy);
}

TEST(ParamStorage, SequenceWrapKeepsTheNewest) {
    host::RamNvm nvm(256);
    ParamStorage store(nvm, 1);
    const auto a = makeSet(1, 8);
    ASSERT_EQ(store.save(a.data(), a.size()), StorageStatus::Ok);
    // Rewrite slot 0's sequence to 0xFFFFFFFF (and its CRC), then save twice across the wrap.
    auto& raw = nvm.raw();
    for (int i = 12; i < 16; ++i) raw[i] = 0xFF;
    const uint32_t crc = storage::crc32(raw.data(), 16 + 8);
    for (int i = 0; i < 4; ++i) raw[24 + i] = static_cast<uint8_t>(crc >> (8 * i));
    const auto b = makeSet(2, 8);
    ASSERT_EQ(store.save(b.data(), b.size()), StorageStatus::Ok);  // sequence 0, slot 1
    StorageStatus status;
    EXPECT_EQ(loadSet(store, status), b);
}

// For every byte offset of a save (erase + header + payload + CRC): after the power cut the load
// yields the old set or the new one, never a corrupt one, and never nothing once one was stored.
void interruptEveryByte(bool flash, bool withPreviousSet) {
    const size_t kSize = 2 * 96;
    const auto oldSet = makeSet(1, 50), newSet = makeSet(2, 57);
    size_t total = 0;
    {
        host::RamNvm nvm(kSize, flash);
        ParamStorage store(nvm, 1);
        if (withPreviousSet) store.save(oldSet.data(), oldSet.size());
        const size_t before = nvm.bytesTouched();
        ASSERT_EQ(store.save(newSet.data(), newSet.size()), StorageStatus::Ok);
        total = nvm.bytesTouched() - before;
    }
    ASSERT_EQ(total, kSize / 2 + 16 + newSet.size() + 4);
    int sawOld = 0, sawNew = 0, sawNone = 0;
    for (size_t cut = 0; cut <= total; ++cut) {
        host::RamNvm nvm(kSize, flash);
        ParamStorage store(nvm, 1);
        if (withPreviousSet) {
            // Two earlier saves, so the slot being overwritten holds a valid, older copy.
            const auto older = makeSet(9, 44);
            ASSERT_EQ(store.save(older.data(), older.size()), StorageStatus::Ok);
            ASSERT_EQ(store.save(oldSet.data(), oldSet.size()), StorageStatus::Ok);
        }
        nvm.cutPowerAfter(cut);
        const auto saved = store.save(newSet.data(), newSet.size());
        nvm.restorePower();
        StorageStatus status;
        const auto loaded = loadSet(store, status);
        if (cut < total) {
            EXPECT_EQ(saved, StorageStatus::NvmError) << "cut " << cut;
        }
        if (status == StorageStatus::NoValidCopy) {
            EXPECT_FALSE(withPreviousSet) << "cut " << cut << ": neither set";
            ++sawNone;
            continue;
        }
        ASSERT_EQ(status, StorageStatus::Ok) << "cut " << cut;
        if (loaded == newSet) {
            ++sawNew;
        } else {
            EXPECT_EQ(loaded, oldSet) << "cut " << cut << ": corrupt set";
            EXPECT_TRUE(withPreviousSet);
            ++sawOld;
        }
        if (cut == total) {
            EXPECT_EQ(loaded, newSet);
        }
    }
    std::printf("%s, %s: %zu cut points: old %d, new %d, none %d, corrupt 0\n",
                flash ? "flash" : "ram", withPreviousSet ? "previous set" : "first save", total + 1,
                sawOld, sawNew, sawNone);
    EXPECT_GT(sawNew, 0);
    if (flash && withPreviousSet) {
        // The README's figure: the CRC is written last, so only the complete save (the last of
        // the total + 1 cut points) yields the new set; every earlier cut the old one.
        EXPECT_EQ(total + 1, 174u);
        EXPECT_EQ(sawNew, 1);
        EXPECT_EQ(sawOld, int(total));
    }
}

TEST(ParamStorage, InterruptedAtEveryByteKeepsOldOrNew) {
    interruptEveryByte(true, true);
}
TEST(ParamStorage, InterruptedAtEveryByteRamSemantics) {
    interruptEveryByte(false, true);
}
TEST(ParamStorage, InterruptedFirstSaveYieldsNothingOrNew) {
    interruptEveryByte(true, false);
}

TEST(FileNvm, PersistsAcrossReopen) {
    const auto path = std::filesystem::temp_directory_path() /
                      ("imu_fw_nvm_" + std::to_string(::getpid()) + ".bin");
    std::filesystem::remove(path);
    const auto set = makeSet(5, 33);
    {
        host::FileNvm nvm(path.string(), 512);
        ASSERT_TRUE(nvm.ok());
        ParamStorage store(nvm, 1);
        ASSERT_EQ(store.save(set.data(), set.size()), StorageStatus::Ok);
    }
    EXPECT_EQ(std::filesystem::file_size(path), 512u);
    {
        host::FileNvm nvm(path.string(), 512);
        ParamStorage store(nvm, 1);
        StorageStatus status;
        EXPECT_EQ(loadSet(store, status), set);
        EXPECT_EQ(status, StorageStatus::Ok);
    }
    std::filesystem::remove(path);
}

}  // namespace
