#pragma once
// One request answered by a PARAM_VALUE, with its timeout and retries: a PARAM_SET verified by
// its echo, the one primitive behind the parameter client and the calibration write-back (which
// also checks its read-backs, PARAM_REQUEST_READ, against the value it expects with it). The
// caller sends; this says whether an answer proves the value, when to send again and when to
// give up, so nothing waits forever. Time is passed in (seconds, any monotonic origin).
//
//   ParamRequest r;
//   r.start(value, now);  transport.sendSet(name, value);   // the first send
//   r.onValue(echo, now)  == ParamRequest::Answer::Matches  -> verified
//   r.poll(now)           == ParamRequest::Step::Send       -> send again (counted)
//                         == ParamRequest::Step::GiveUp     -> every send timed out
#include <optional>

namespace imu::vehicle {

// Whether a PARAM_VALUE carries `want`. A float32 parameter travels as an IEEE single both ways,
// so a device that holds the value echoes the same float; the slack of 4 ulps (relative to the
// value, not to max(1, |value|)) lets through a device that keeps it as double or in other units,
// and nothing else: with an absolute floor 2.9e-5 would pass as an echo of EKF_BIAS_RW = 2e-5.
bool paramValueMatches(float want, float got);

struct ParamRequestPolicy {
    double timeoutS = 0.5;  // wait for an answer before sending again, s
    int maxSends = 6;       // sends before giving up
};

class ParamRequest {
  public:
    enum class Step { Wait, Send, GiveUp };
    enum class Answer { Ignored, Matches, Differs };

    ParamRequest() = default;
    explicit ParamRequest(ParamRequestPolicy policy) : policy_(policy) {}

    // A new request for `value`, sent for the first time at `now` (the caller sends).
    void start(float value, double now);
    // A PARAM_VALUE of the parameter at `now`. Ignored when no request is open or it arrived
    // before the first send (it answers something earlier). Another value is remembered (a stale
    // broadcast, or the device refusing): the caller decides whether a timeout or repeated
    // answers settle it.
    Answer onValue(float value, double now);
    // At `now`: wait, send again (counted as sent at `now`), or give up (the last send timed
    // out and the limit is reached). Wait when no request is open.
    Step poll(double now);
    // Closes the request (answered, or the caller gave up on it).
    void close() { open_ = false; }

    bool open() const { return open_; }
    float value() const { return value_; }
    int sends() const { return sends_; }
    double firstSentAt() const { return firstSentAt_; }
    // The last answer that did not carry the value, and how many there were.
    const std::optional<float>& mismatch() const { return mismatch_; }
    int mismatches() const { return mismatches_; }
    bool answered() const { return answered_; }  // any answer at all
    float lastAnswer() const { return lastAnswer_; }

  private:
    ParamRequestPolicy policy_{};
    bool open_ = false;
    float value_ = 0;
    double firstSentAt_ = 0;
    double sentAt_ = 0;
    int sends_ = 0;
    std::optional<float> mismatch_;
    int mismatches_ = 0;
    bool answered_ = false;
    float lastAnswer_ = 0;
};

}  // namespace imu::vehicle
