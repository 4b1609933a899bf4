#pragma once
// Fetches the whole parameter set and writes single parameters over a lossy link (the
// QGroundControl idea, kept small): PARAM_REQUEST_LIST, then PARAM_REQUEST_READ for every index
// still missing, PARAM_SET verified by the PARAM_VALUE echo. Every wait has a timeout and every
// retry a limit, so nothing hangs. Not thread-safe: its owner serialises calls (Vehicle does).
// Time is passed in (seconds, any monotonic origin), so tests drive it without sleeping.
#include <cstdint>
#include <deque>
#include <map>
#include <set>
#include <string>
#include <vector>

#include "protocol/enums.hpp"
#include "vehicle/param_request.hpp"
#include "vehicle/vehicle_inputs.hpp"

namespace imu::vehicle {

// What the client sends; the link side turns these into MAVLink frames. Must not call back into
// the client synchronously.
class ParameterTransport {
  public:
    virtual ~ParameterTransport() = default;
    virtual void sendRequestList() = 0;
    virtual void sendRequestRead(uint16_t index) = 0;
    virtual void sendSet(const std::string& name, float value, uint8_t type) = 0;
};

struct ParameterClientSettings {
    double listTimeoutS = 1.0;      // silence after PARAM_REQUEST_LIST before acting, s
    double readTimeoutS = 0.3;      // wait for answers to one round of PARAM_REQUEST_READ, s
    int maxListRetries = 3;         // PARAM_REQUEST_LIST re-sent this many times with no answer
    int maxReadRetries = 10;        // per missing index
    std::size_t readsPerRound = 8;  // PARAM_REQUEST_READ sent per round (keeps the link usable)
    double setTimeoutS = 0.5;       // wait for the echo of PARAM_SET, s
    int maxSetRetries = 5;          // PARAM_SET re-sent this many times with no matching echo
};

enum class FetchState { Idle, Listing, FillingGaps, Complete, Failed };
const char* toString(FetchState s);

struct FetchProgress {
    FetchState state = FetchState::Idle;
    std::size_t received = 0;
    std::size_t expected = 0;  // 0 until the vehicle said how many
    unsigned long requestsSent = 0;
    std::string message;  // why it failed, or what it is doing
};

struct SetOutcome {
    std::string name;
    float requested = 0;
    float echoed = 0;
    bool ok = false;
    bool answered = false;  // the vehicle echoed, with another value (refused the new one)
    int attempts = 0;
    std::string message;
};

class ParameterClient {
  public:
    ParameterClient(ParameterTransport& transport, ParameterClientSettings settings = {});

    // Starts (or restarts) fetching the full set.
    void fetchAll(double now);
    // Writes one parameter; the outcome appears in takeSetOutcomes(). A second set of the same
    // name replaces the pending one.
    void setParameter(const std::string& name, float value, uint8_t type, double now);
    // Feed every PARAM_VALUE here.
    void onParamValue(const ParamValueInput& m, double now);
    // Call regularly (10 Hz or faster): drives timeouts and retries.
    void tick(double now);

    FetchProgress progress() const;
    std::vector<uint16_t> missingIndices() const;
    bool setPending(const std::string& name) const { return pendingSets_.count(name) > 0; }
    std::vector<SetOutcome> takeSetOutcomes();
    // The values as last received (name -> value).
    const std::map<std::string, ParamValueInput>& values() const { return values_; }

  private:
    struct PendingSet {
        uint8_t type = mavlink::MAV_PARAM_TYPE_REAL32;
        ParamRequest request;  // the PARAM_SET, verified by its echo
    };
    void sendReadRound(double now);
    void fail(std::string message);

    ParameterTransport& transport_;
    ParameterClientSettings settings_;
    FetchState state_ = FetchState::Idle;
    std::string message_;
    double lastActivity_ = 0;
    int listRetries_ = 0;
    std::size_t expected_ = 0;
    std::set<uint16_t> receivedIndices_;
    std::map<uint16_t, int> readRetries_;
    unsigned long requestsSent_ = 0;
    std::map<std::string, ParamValueInput> values_;
    std::map<std::string, PendingSet> pendingSets_;
    std::vector<SetOutcome> outcomes_;
};

}  // namespace imu::vehicle
