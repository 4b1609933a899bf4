// The parameter store over arbitrary flash contents, as the firmware loads it at boot
// (FirmwareApp::loadParams): ParamStorage::load of the A/B slots, then Parameters::deserialize.
// The input is used twice: as the raw flash image (mostly rejected by the CRC), and as a payload
// saved through ParamStorage (so the CRC checks and deserialize sees arbitrary records).
// Invariants: a load reports a length within the caller's buffer and slot; every parameter ends
// finite and within its [min, max]; the record counts add up.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "app/params.hpp"
#include "fuzz_check.hpp"
#include "port/host/ram_nvm.hpp"
#include "storage/param_storage.hpp"

using namespace imu::fw;

namespace {

constexpr std::size_t kNvmBytes = 4096;  // as the host port and the STM32 port use
constexpr std::uint16_t kPayloadVersion = 1;

void loadAndApply(hal::Nvm& nvm) {
    storage::ParamStorage store(nvm, kPayloadVersion);
    std::uint8_t blob[app::Parameters::kBlobCapacity + 64];
    const storage::LoadResult r = store.load(blob, sizeof blob);
    if (r.status == storage::StorageStatus::Ok || r.status == storage::StorageStatus::WrongVersion)
        FUZZ_CHECK(r.length <= sizeof blob && r.length <= store.capacity());
    if (r.status != storage::StorageStatus::Ok) return;
    app::Parameters params;
    const app::ParamLoadReport report = params.deserialize(blob, r.length);
    if (!report.malformed) {
        const std::size_t count = std::size_t(blob[0]) | (std::size_t(blob[1]) << 8);
        FUZZ_CHECK(std::size_t(report.applied) + report.unknown + report.outOfRange == count);
    }
    for (std::size_t i = 0; i < app::kParamCount; ++i) {
        const float v = params.get(static_cast<app::Param>(i));
        FUZZ_CHECK(std::isfinite(v));
        FUZZ_CHECK(v >= app::kParamTable[i].min && v <= app::kParamTable[i].max);
    }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    host::RamNvm image(kNvmBytes, false);
    image.write(0, data, size < kNvmBytes ? size : kNvmBytes);
    loadAndApply(image);

    host::RamNvm saved(kNvmBytes);
    storage::ParamStorage store(saved, kPayloadVersion);
    if (store.save(data, size) == storage::StorageStatus::Ok) {
        std::vector<std::uint8_t> back(store.capacity());
        const storage::LoadResult r = store.load(back.data(), back.size());
        FUZZ_CHECK(r.status == storage::StorageStatus::Ok && r.length == size);
        for (std::size_t i = 0; i < size; ++i) FUZZ_CHECK(back[i] == data[i]);
        loadAndApply(saved);
    } else {
        FUZZ_CHECK(size > store.capacity());
    }
    return 0;
}
