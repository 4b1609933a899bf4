#pragma once
// The parameter service: the set (params.hpp), the MAVLink parameter protocol (PARAM_REQUEST_LIST
// paced by the reply queue, PARAM_REQUEST_READ, PARAM_SET answered by its PARAM_VALUE echo), the
// stored copy in non-volatile memory, and applying the set to the filter and the streams.
#include <array>
#include <cstddef>
#include <cstdint>

#include "app/app_counters.hpp"
#include "app/attitude_filter.hpp"
#include "app/mavlink_tx.hpp"
#include "app/params.hpp"
#include "app/status_text.hpp"
#include "app/stream_schedule.hpp"
#include "app/text_format.hpp"
#include "hal/nvm.hpp"
#include "protocol/enums.hpp"
#include "protocol/msg_param.hpp"
#include "storage/param_storage.hpp"

namespace imu::fw::app {

class ParamService {
  public:
    static constexpr uint16_t kPayloadVersion = 1;

    ParamService(AttitudeFilter& filter, StreamSchedule& schedule, MavlinkTx& tx, hal::Nvm& nvm,
                 AppCounters& counters)
        : filter_(filter),
          schedule_(schedule),
          tx_(tx),
          storage_(nvm, kPayloadVersion),
          counters_(counters) {}

    const Parameters& params() const { return params_; }

    // The filter's settings and the stream rates from the current set.
    void apply() {
        filter_.configure(params_);
        schedule_.setRate(Stream::Heartbeat, 1.0f);
        schedule_.setRate(Stream::SysStatus, params_.get(Param::SrSysStat));
        schedule_.setRate(Stream::Attitude, params_.get(Param::SrAtt));
        schedule_.setRate(Stream::AttitudeQuaternion, params_.get(Param::SrAttQ));
        schedule_.setRate(Stream::RawImu, params_.get(Param::SrRawImu));
        schedule_.setRate(Stream::ScaledImu, params_.get(Param::SrScaledImu));
    }

    // PARAM_REQUEST_LIST: the whole set goes out as the reply queue has room (serviceList()).
    void startList() { listCursor_ = 0; }
    void serviceList() {
        while (listCursor_ < kParamCount && tx_.replyRoom(40)) sendParamValue(listCursor_++);
    }

    void handleRead(const mavlink::msg::ParamRequestRead& m) {
        int index = m.paramIndex;
        if (index < 0) index = Parameters::find(m.paramId.data());
        if (index < 0 || static_cast<size_t>(index) >= kParamCount) {
            unknown(m.paramId);
            return;
        }
        sendParamValue(static_cast<size_t>(index));
    }

    // Sets and applies the value when it is in range, else says why; either way the PARAM_VALUE
    // echo carries the value now held.
    void handleSet(const mavlink::msg::ParamSet& m) {
        const int index = Parameters::find(m.paramId.data());
        if (index < 0) {
            unknown(m.paramId);
            return;
        }
        const size_t i = static_cast<size_t>(index);
        if (params_.set(i, m.paramValue) != SetResult::Ok) {
            ++counters_.paramRejected;
            FixedText<50> t;
            t.append(Parameters::name(i)).append(" ");
            appendFloat(t, m.paramValue).append(" rejected: ");
            appendFloat(t, kParamTable[i].min, 4).append("..");
            appendFloat(t, kParamTable[i].max, 4);
            sendStatusText(tx_, mavlink::MAV_SEVERITY_WARNING, t.c_str());
        } else {
            ++counters_.paramSets;
            apply();
        }
        sendParamValue(i);
    }

    // Sets and applies one value (no echo); false when out of range.
    bool set(size_t index, float value) {
        if (params_.set(index, value) != SetResult::Ok) return false;
        apply();
        return true;
    }

    void resetDefaults() {
        params_.resetDefaults();
        apply();
    }

    // The stored set; at boot a missing or bad one means the defaults, later it changes nothing.
    // Not applied: the caller applies.
    bool load(bool atBoot) {
        uint8_t blob[Parameters::kBlobCapacity + 64];
        const storage::LoadResult r = storage_.load(blob, sizeof blob);
        FixedText<50> t;
        if (r.status != storage::StorageStatus::Ok) {
            if (atBoot) params_.resetDefaults();
            t.append("params: ").append(storage::describe(r.status));
            t.append(atBoot ? ", defaults" : ", unchanged");
            sendStatusText(tx_,
                           r.status == storage::StorageStatus::NoValidCopy
                               ? mavlink::MAV_SEVERITY_NOTICE
                               : mavlink::MAV_SEVERITY_ERROR,
                           t.c_str());
            return false;
        }
        const ParamLoadReport report = params_.deserialize(blob, r.length);
        if (report.malformed) {
            params_.resetDefaults();
            sendStatusText(tx_, mavlink::MAV_SEVERITY_ERROR,
                           "params: stored set malformed, defaults");
            return false;
        }
        t.append("params loaded: ").appendUnsigned(report.applied).append(" set");
        if (report.outOfRange > 0)
            t.append(", ").appendUnsigned(report.outOfRange).append(" out of range");
        sendStatusText(
            tx_, report.outOfRange > 0 ? mavlink::MAV_SEVERITY_WARNING : mavlink::MAV_SEVERITY_INFO,
            t.c_str());
        return true;
    }

    bool save() {
        uint8_t blob[Parameters::kBlobCapacity];
        const size_t n = params_.serialize(blob, sizeof blob);
        const storage::StorageStatus s = storage_.save(blob, n);
        FixedText<50> t;
        t.append("params save: ").append(storage::describe(s));
        sendStatusText(tx_,
                       s == storage::StorageStatus::Ok ? mavlink::MAV_SEVERITY_INFO
                                                       : mavlink::MAV_SEVERITY_ERROR,
                       t.c_str());
        return s == storage::StorageStatus::Ok;
    }

  private:
    void sendParamValue(size_t index) {
        mavlink::msg::ParamValue m;
        m.paramValue = params_.at(index);
        m.paramCount = static_cast<uint16_t>(kParamCount);
        m.paramIndex = static_cast<uint16_t>(index);
        const char* name = Parameters::name(index);
        for (size_t k = 0; k < kParamIdLength && name[k] != '\0'; ++k) m.paramId[k] = name[k];
        m.paramType = mavlink::MAV_PARAM_TYPE_REAL32;
        tx_.send(m, Priority::Reply);
    }

    void unknown(const std::array<char, 16>& id) {
        ++counters_.unknownParams;
        FixedText<50> t;
        t.append("unknown param ");
        for (size_t k = 0; k < id.size() && id[k] != '\0'; ++k)
            t.appendChar(id[k] >= 0x20 ? id[k] : '?');
        sendStatusText(tx_, mavlink::MAV_SEVERITY_WARNING, t.c_str());
    }

    Parameters params_{};
    AttitudeFilter& filter_;
    StreamSchedule& schedule_;
    MavlinkTx& tx_;
    storage::ParamStorage storage_;
    AppCounters& counters_;
    size_t listCursor_{kParamCount};
};

}  // namespace imu::fw::app
