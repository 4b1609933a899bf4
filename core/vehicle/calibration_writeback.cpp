#include "vehicle/calibration_writeback.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "protocol/enums.hpp"

namespace imu::vehicle {
namespace {

// Read-back answers that disagree this often (each after a fresh request) are the truth, not a
// stale echo.
constexpr int kMismatchesToBelieve = 3;

std::string value(float v) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.6g", static_cast<double>(v));
    return buf;
}

bool isRead(WritebackPhase p) {
    return p == WritebackPhase::ReadingPrevious || p == WritebackPhase::Verifying ||
           p == WritebackPhase::RestoreVerifying;
}
bool isWrite(WritebackPhase p) {
    return p == WritebackPhase::Writing || p == WritebackPhase::Restoring;
}
bool isStore(WritebackPhase p) {
    return p == WritebackPhase::Storing || p == WritebackPhase::RestoreStoring;
}

}  // namespace

const char* toString(WritebackPhase phase) {
    switch (phase) {
        case WritebackPhase::Idle:
            return "idle";
        case WritebackPhase::ReadingPrevious:
            return "reading the current calibration";
        case WritebackPhase::Writing:
            return "writing";
        case WritebackPhase::Storing:
            return "storing";
        case WritebackPhase::Verifying:
            return "reading back";
        case WritebackPhase::Restoring:
            return "restoring the previous values";
        case WritebackPhase::RestoreStoring:
            return "storing the previous values";
        case WritebackPhase::RestoreVerifying:
            return "reading back the previous values";
        case WritebackPhase::Finished:
            return "finished";
    }
    return "?";
}

const char* toString(DeviceCalibrationState state) {
    switch (state) {
        case DeviceCalibrationState::Unknown:
            return "unknown";
        case DeviceCalibrationState::Unchanged:
            return "unchanged";
        case DeviceCalibrationState::NewStored:
            return "new values stored";
        case DeviceCalibrationState::OldRestored:
            return "previous values restored";
        case DeviceCalibrationState::Mixed:
            return "mixed";
    }
    return "?";
}

const char* toString(ParamHolds holds) {
    switch (holds) {
        case ParamHolds::Unknown:
            return "unknown";
        case ParamHolds::New:
            return "new";
        case ParamHolds::Previous:
            return "previous";
        case ParamHolds::Other:
            return "other";
    }
    return "?";
}

CalibrationWriteback::CalibrationWriteback(CalibrationTransport& transport,
                                           CalibrationWritebackSettings settings)
    : transport_(transport), settings_(settings) {}

unsigned CalibrationWriteback::start(const calibration::ScaleBias& sb, double now) {
    ++attempt_;
    outcome_ = WritebackOutcome{};
    outcome_.attempt = attempt_;
    requests_ = {};
    anySetSent_ = storeSent_ = storePending_ = restoreStored_ = false;
    storeAttempts_ = 0;
    failure_.clear();
    restoreNote_.clear();
    restoreFailed_.clear();
    lastConfirmed_ = {};
    for (std::size_t i = 0; i < kMagCalParamCount; ++i) {
        WritebackParam& p = outcome_.params[i];
        p.name = kMagCalParamNames[i];
        p.requested = static_cast<float>(i < 3 ? sb.scale[static_cast<Eigen::Index>(i)]
                                               : sb.offset[static_cast<Eigen::Index>(i - 3)]);
    }
    for (std::size_t i = 0; i < kMagCalParamCount; ++i) {
        const float v = outcome_.params[i].requested;
        const fw::app::ParamDef& def = fw::app::paramDef(kMagCalParams[i]);
        if (!(std::isfinite(v) && v >= def.min && v <= def.max)) {
            const std::string range = value(def.min) + ".." + value(def.max);
            phase_ = WritebackPhase::ReadingPrevious;
            finish(DeviceCalibrationState::Unchanged,
                   outcome_.params[i].name + " = " + value(v) +
                       " is outside the firmware's range " + range +
                       ": nothing was sent, the device is unchanged");
            return attempt_;
        }
    }
    phase_ = WritebackPhase::ReadingPrevious;
    beginReads(now);
    return attempt_;
}

// Opens the request for param i (answers from before `now` are not ours) and sends it.
void CalibrationWriteback::request(std::size_t i, float value, double now) {
    requests_[i] = ParamRequest({settings_.timeoutS, settings_.maxAttempts});
    requests_[i].start(value, now);
    transmit(i);
}

void CalibrationWriteback::transmit(std::size_t i) {
    const std::string& name = outcome_.params[i].name;
    if (isWrite(phase_)) {
        transport_.sendParamSet(name, requests_[i].value());
        anySetSent_ = true;
    } else {
        transport_.sendParamRead(name);
    }
    ++outcome_.requestsSent;
}

void CalibrationWriteback::beginReads(double now) {
    outcome_.phase = phase_;
    for (std::size_t i = 0; i < kMagCalParamCount; ++i) {
        // A read-back counts only what it hears itself.
        if (outcome_.params[i].device) lastConfirmed_[i] = outcome_.params[i].device;
        outcome_.params[i].device.reset();
        request(i,
                phase_ == WritebackPhase::Verifying ? outcome_.params[i].requested
                                                    : outcome_.params[i].previous,
                now);
    }
}

void CalibrationWriteback::beginWrites(bool restore, double now) {
    phase_ = restore ? WritebackPhase::Restoring : WritebackPhase::Writing;
    outcome_.phase = phase_;
    for (std::size_t i = 0; i < kMagCalParamCount; ++i)
        request(i, restore ? outcome_.params[i].previous : outcome_.params[i].requested, now);
}

void CalibrationWriteback::beginStore(double now) {
    outcome_.phase = phase_;
    storePending_ = true;
    storeAttempts_ = 1;
    storeSentAt_ = storeFirstSentAt_ = now;
    storeSent_ = true;
    transport_.sendStorageWrite();
    ++outcome_.requestsSent;
}

bool CalibrationWriteback::allDone() const {
    return std::none_of(requests_.begin(), requests_.end(),
                        [](const ParamRequest& r) { return r.open(); });
}

void CalibrationWriteback::onParamValue(const ParamValueInput& m, double now) {
    if (!busy() || isStore(phase_)) return;
    const auto it = std::find(kMagCalParamNames.begin(), kMagCalParamNames.end(), m.name);
    if (it == kMagCalParamNames.end()) return;
    const auto i = static_cast<std::size_t>(it - kMagCalParamNames.begin());
    ParamRequest& r = requests_[i];
    const ParamRequest::Answer answer = r.onValue(m.value, now);
    if (answer == ParamRequest::Answer::Ignored) return;  // not asked for (yet)
    WritebackParam& p = outcome_.params[i];
    if (phase_ == WritebackPhase::ReadingPrevious) {
        p.previous = m.value;
        p.previousKnown = std::isfinite(m.value);
        p.device = m.value;
        if (p.previousKnown) r.close();
    } else if (answer == ParamRequest::Answer::Matches) {
        p.device = m.value;
        r.close();
    } else if (isRead(phase_) && r.mismatches() >= kMismatchesToBelieve) {
        // Read-backs that keep disagreeing are the truth; a single one may be an earlier
        // request's answer (and a write's other echo the device refusing: the timeout decides).
        p.device = m.value;
        r.close();
    }
    if (allDone()) advance(now);
}

void CalibrationWriteback::advance(double now) {
    switch (phase_) {
        case WritebackPhase::ReadingPrevious:
            beginWrites(false, now);
            break;
        case WritebackPhase::Writing:
            phase_ = WritebackPhase::Storing;
            beginStore(now);
            break;
        case WritebackPhase::Verifying: {
            std::string wrong;
            for (std::size_t i = 0; i < kMagCalParamCount; ++i) {
                const WritebackParam& p = outcome_.params[i];
                if (p.device && paramValueMatches(p.requested, *p.device)) continue;
                wrong += (wrong.empty() ? "" : ", ") + p.name + " reads " +
                         (p.device ? value(*p.device) : std::string("nothing")) + " instead of " +
                         value(p.requested);
            }
            if (wrong.empty()) {
                classify();
                std::string msg = "written, stored and read back:";
                for (const auto& p : outcome_.params)
                    msg += " " + p.name + " " + value(p.requested);
                finish(DeviceCalibrationState::NewStored, msg);
            } else {
                startRestore("the read-back after storing disagrees: " + wrong, now);
            }
            break;
        }
        case WritebackPhase::Restoring:
            if (storeSent_) {
                phase_ = WritebackPhase::RestoreStoring;
                beginStore(now);
            } else {
                phase_ = WritebackPhase::RestoreVerifying;
                beginReads(now);
            }
            break;
        case WritebackPhase::RestoreVerifying:
            finishAfterRestore();
            break;
        default:
            break;
    }
}

void CalibrationWriteback::onCommandAck(const CommandAckInput& m, double now) {
    if (!isStore(phase_) || !storePending_ || m.command != mavlink::MAV_CMD_PREFLIGHT_STORAGE ||
        now < storeFirstSentAt_)
        return;
    if (m.result == mavlink::MAV_RESULT_IN_PROGRESS) return;
    storePending_ = false;
    const bool accepted = m.result == mavlink::MAV_RESULT_ACCEPTED;
    if (phase_ == WritebackPhase::Storing) {
        if (accepted) {
            outcome_.newValuesStored = true;
            phase_ = WritebackPhase::Verifying;
            beginReads(now);
        } else {
            storeSent_ = false;  // refused: the stored set is as it was
            startRestore("the device refused the storage write (MAV_RESULT " +
                             std::to_string(m.result) + ")",
                         now);
        }
    } else {
        restoreStored_ = accepted;
        if (!accepted)
            restoreNote_ = "the device refused to store the previous values (MAV_RESULT " +
                           std::to_string(m.result) + ")";
        phase_ = WritebackPhase::RestoreVerifying;
        beginReads(now);
    }
}

void CalibrationWriteback::tick(double now) {
    if (!busy()) return;
    if (isStore(phase_)) {
        if (!storePending_ || now - storeSentAt_ <= settings_.timeoutS) return;
        if (storeAttempts_ < settings_.maxAttempts) {
            ++storeAttempts_;
            storeSentAt_ = now;
            transport_.sendStorageWrite();
            ++outcome_.requestsSent;
            return;
        }
        storePending_ = false;
        const std::string why = "no COMMAND_ACK to the storage write after " +
                                std::to_string(storeAttempts_) + " tries";
        if (phase_ == WritebackPhase::Storing) {
            startRestore(why, now);
        } else {
            restoreNote_ = why + " (previous values)";
            phase_ = WritebackPhase::RestoreVerifying;
            beginReads(now);
        }
        return;
    }
    for (std::size_t i = 0; i < kMagCalParamCount && busy() && !isStore(phase_); ++i) {
        switch (requests_[i].poll(now)) {
            case ParamRequest::Step::Wait:
                break;
            case ParamRequest::Step::Send:
                transmit(i);
                break;
            case ParamRequest::Step::GiveUp:
                giveUp(i, now);
                break;
        }
    }
}

void CalibrationWriteback::giveUp(std::size_t i, double now) {
    ParamRequest& r = requests_[i];
    WritebackParam& p = outcome_.params[i];
    r.close();
    const std::string tries = std::to_string(r.sends());
    switch (phase_) {
        case WritebackPhase::ReadingPrevious:
            finish(DeviceCalibrationState::Unchanged,
                   "could not read the current " + p.name + " (no answer to " + tries +
                       " PARAM_REQUEST_READ): nothing was written, the device is unchanged");
            return;
        case WritebackPhase::Writing:
            startRestore(r.mismatch()
                             ? p.name + ": the device answers " + value(*r.mismatch()) +
                                   " instead of " + value(r.value()) +
                                   " (out of range or read-only?)"
                             : p.name + ": no PARAM_VALUE echo after " + tries + " PARAM_SET",
                         now);
            return;
        case WritebackPhase::Verifying:
            if (r.mismatch()) p.device = r.mismatch();
            // the read-back check in advance() names it
            break;
        case WritebackPhase::Restoring:
            if (r.mismatch()) p.device = r.mismatch();
            restoreFailed_ += (restoreFailed_.empty() ? "" : ", ") + p.name;
            break;
        case WritebackPhase::RestoreVerifying:
            if (r.mismatch()) p.device = r.mismatch();
            break;
        default:
            break;
    }
    if (allDone()) advance(now);
}

void CalibrationWriteback::startRestore(const std::string& why, double now) {
    failure_ = why;
    if (!anySetSent_) {
        finish(DeviceCalibrationState::Unchanged, why +
                                                      ": nothing was written, the device is "
                                                      "unchanged");
        return;
    }
    beginWrites(true, now);
}

void CalibrationWriteback::cancel(double now) {
    if (!busy()) return;
    outcome_.cancelled = true;
    if (phase_ == WritebackPhase::Restoring || phase_ == WritebackPhase::RestoreStoring ||
        phase_ == WritebackPhase::RestoreVerifying)
        return;  // already putting the previous values back
    storePending_ = false;
    startRestore("cancelled", now);
}

void CalibrationWriteback::classify() {
    const bool restoring = !failure_.empty();
    for (auto& p : outcome_.params) {
        if (!p.device) {
            p.holds = ParamHolds::Unknown;
        } else if (restoring && p.previousKnown && paramValueMatches(p.previous, *p.device)) {
            p.holds = ParamHolds::Previous;
        } else if (paramValueMatches(p.requested, *p.device)) {
            p.holds = ParamHolds::New;
        } else if (p.previousKnown && paramValueMatches(p.previous, *p.device)) {
            p.holds = ParamHolds::Previous;
        } else {
            p.holds = ParamHolds::Other;
        }
    }
}

std::string CalibrationWriteback::describeParams() const {
    std::string s;
    for (const auto& p : outcome_.params) {
        s += (s.empty() ? "" : ", ") + p.name + " ";
        if (!p.device) {
            const auto& last =
                lastConfirmed_[static_cast<std::size_t>(&p - outcome_.params.data())];
            s += last ? "unknown (no answer; last confirmed " + value(*last) + ")"
                      : "unknown (no answer)";
        } else {
            s += value(*p.device) + " (" + toString(p.holds) + ")";
        }
    }
    return s;
}

void CalibrationWriteback::finishAfterRestore() {
    classify();
    const bool allPrevious =
        std::all_of(outcome_.params.begin(), outcome_.params.end(),
                    [](const WritebackParam& p) { return p.holds == ParamHolds::Previous; });
    std::string msg = failure_;
    if (allPrevious && (!storeSent_ || restoreStored_)) {
        msg += storeSent_ ? "; the previous values were written back, stored and read back"
                          : "; the previous values were written back and read back";
        finish(DeviceCalibrationState::OldRestored, msg);
        return;
    }
    if (allPrevious) {
        msg += "; the previous values are back in use but storing them was not confirmed (" +
               restoreNote_ + "): after a restart the device may load the new values";
    } else {
        msg += "; restoring failed";
        if (!restoreFailed_.empty())
            restoreNote_ += (restoreNote_.empty() ? "" : "; ") + restoreFailed_ +
                            ": the previous value was not confirmed";
        if (!restoreNote_.empty()) msg += " (" + restoreNote_ + ")";
        msg += ", the device holds a mix: " + describeParams();
        if (outcome_.newValuesStored) msg += "; the new values were stored";
    }
    finish(DeviceCalibrationState::Mixed, msg);
}

void CalibrationWriteback::finish(DeviceCalibrationState state, std::string message) {
    phase_ = WritebackPhase::Finished;
    outcome_.phase = phase_;
    outcome_.finished = true;
    outcome_.state = state;
    outcome_.success = state == DeviceCalibrationState::NewStored && failure_.empty();
    if (outcome_.cancelled && message.rfind("cancelled", 0) != 0) message = "cancelled: " + message;
    outcome_.message = std::move(message);
    if (state == DeviceCalibrationState::Unchanged) {
        for (auto& p : outcome_.params)
            p.holds = p.previousKnown ? ParamHolds::Previous : ParamHolds::Unknown;
    }
}

}  // namespace imu::vehicle
