#pragma once
// Writes a magnetometer calibration (MAG_SX MAG_SY MAG_SZ MAG_BX MAG_BY MAG_BZ) to the device and
// proves it: read the current six (kept for restoring), PARAM_SET each confirmed by its
// PARAM_VALUE echo, MAV_CMD_PREFLIGHT_STORAGE write confirmed by COMMAND_ACK, a full read-back.
// On any failure or a cancel after the first PARAM_SET, the previous values go back the same
// way (and are stored again when the new ones may have been). The outcome says exactly what the
// device holds: new values stored, old values restored, unchanged, or a mix (which param holds
// what).
//
// Stale answers never complete a new attempt: each start() is a new attempt, every wait belongs
// to the attempt and the request that opened it, answers that arrive before that request or do
// not carry the value being written are ignored. Qt-free, time passed in (seconds, monotonic),
// retries on loss with a limit so it never hangs. Not thread-safe.
#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <optional>
#include <string>

#include "app/param_table.hpp"
#include "calibration/scale_bias.hpp"
#include "vehicle/param_request.hpp"
#include "vehicle/vehicle_inputs.hpp"

namespace imu::vehicle {

// What the write-back sends; the link side turns these into MAVLink frames. Must not call back
// into the write-back synchronously.
class CalibrationTransport {
  public:
    virtual ~CalibrationTransport() = default;
    virtual void sendParamRead(const std::string& name) = 0;  // PARAM_REQUEST_READ, index -1
    virtual void sendParamSet(const std::string& name, float value) = 0;  // PARAM_SET, REAL32
    virtual void sendStorageWrite() = 0;  // COMMAND_LONG MAV_CMD_PREFLIGHT_STORAGE, param1 = 1
};

// The six parameters, rows of the firmware's table (firmware/app/param_table.hpp): a value
// outside a row's range is refused before anything is sent.
inline constexpr std::size_t kMagCalParamCount = 6;
inline constexpr std::array<fw::app::Param, kMagCalParamCount> kMagCalParams = {
    fw::app::Param::MagSx, fw::app::Param::MagSy, fw::app::Param::MagSz,
    fw::app::Param::MagBx, fw::app::Param::MagBy, fw::app::Param::MagBz};
inline constexpr std::array<const char*, kMagCalParamCount> kMagCalParamNames = {
    fw::app::paramDef(kMagCalParams[0]).name, fw::app::paramDef(kMagCalParams[1]).name,
    fw::app::paramDef(kMagCalParams[2]).name, fw::app::paramDef(kMagCalParams[3]).name,
    fw::app::paramDef(kMagCalParams[4]).name, fw::app::paramDef(kMagCalParams[5]).name};

struct CalibrationWritebackSettings {
    double timeoutS = 0.4;  // wait for one answer before re-sending, s
    int maxAttempts = 12;   // sends per request before giving up
};

enum class WritebackPhase {
    Idle,
    ReadingPrevious,
    Writing,
    Storing,
    Verifying,
    Restoring,
    RestoreStoring,
    RestoreVerifying,
    Finished,
};
const char* toString(WritebackPhase phase);

// What the device holds when the write-back finished.
enum class DeviceCalibrationState {
    Unknown,      // still running
    Unchanged,    // nothing was written (failed or cancelled before the first PARAM_SET)
    NewStored,    // the new values, verified and stored
    OldRestored,  // the previous values, verified (and stored again where needed)
    Mixed,        // some params hold something else or could not be read: see params
};
const char* toString(DeviceCalibrationState state);

enum class ParamHolds { Unknown, New, Previous, Other };
const char* toString(ParamHolds holds);

struct WritebackParam {
    std::string name;
    float previous = 0;  // read at the start
    bool previousKnown = false;
    float requested = 0;
    std::optional<float> device;  // last value the device reported in this attempt
    ParamHolds holds = ParamHolds::Unknown;
};

struct WritebackOutcome {
    unsigned attempt = 0;
    WritebackPhase phase = WritebackPhase::Idle;
    bool finished = false;
    bool success = false;  // NewStored
    bool cancelled = false;
    DeviceCalibrationState state = DeviceCalibrationState::Unknown;
    bool newValuesStored = false;  // a storage write with the new values was acknowledged
    std::string message;           // what happened, in words, including the device state
    std::array<WritebackParam, kMagCalParamCount> params{};
    unsigned long requestsSent = 0;
};

class CalibrationWriteback {
  public:
    explicit CalibrationWriteback(CalibrationTransport& transport,
                                  CalibrationWritebackSettings settings = {});

    // Starts a new attempt (abandoning any running one without touching the device further);
    // returns its id. sb.scale = MAG_SX..SZ, sb.offset = MAG_BX..BZ (uT).
    unsigned start(const calibration::ScaleBias& sb, double now);
    // Cancel: before the first PARAM_SET nothing changes; after it, the previous values are
    // restored (the outcome says when that is done).
    void cancel(double now);

    void onParamValue(const ParamValueInput& m, double now);
    void onCommandAck(const CommandAckInput& m, double now);
    // Call regularly (10 Hz or faster): timeouts and retries.
    void tick(double now);

    bool busy() const {
        return phase_ != WritebackPhase::Idle && phase_ != WritebackPhase::Finished;
    }
    const WritebackOutcome& outcome() const { return outcome_; }
    unsigned attempt() const { return attempt_; }

  private:
    void beginReads(double now);
    void beginWrites(bool restore, double now);
    void beginStore(double now);
    void request(std::size_t i, float value, double now);
    void transmit(std::size_t i);
    bool allDone() const;
    void advance(double now);
    void giveUp(std::size_t i, double now);
    void startRestore(const std::string& why, double now);
    void finish(DeviceCalibrationState state, std::string message);
    void finishAfterRestore();
    void classify();
    std::string describeParams() const;

    CalibrationTransport& transport_;
    CalibrationWritebackSettings settings_;
    unsigned attempt_ = 0;
    WritebackPhase phase_ = WritebackPhase::Idle;
    WritebackOutcome outcome_;
    // PARAM_SET (Writing, Restoring) or PARAM_REQUEST_READ (the other phases), one per param.
    std::array<ParamRequest, kMagCalParamCount> requests_{};
    bool anySetSent_ = false;
    bool storeSent_ = false;
    bool storePending_ = false;
    double storeSentAt_ = 0;
    double storeFirstSentAt_ = 0;
    int storeAttempts_ = 0;
    bool restoreStored_ = false;
    std::string failure_;        // why the restore started
    std::string restoreNote_;    // what went wrong while restoring
    std::string restoreFailed_;  // params whose previous value was not confirmed
    std::array<std::optional<float>, kMagCalParamCount> lastConfirmed_{};
};

}  // namespace imu::vehicle
