#include "vehicle/mavlink_telemetry_source.hpp"

#include "io/thread_name.hpp"
#include "link/link_factory.hpp"
#include "protocol/text.hpp"
#include "vehicle/clock.hpp"

namespace imu::vehicle {
MavlinkTelemetrySource::MavlinkTelemetrySource(Vehicle& vehicle, link::LinkSpec spec,
                                               MavlinkSourceOptions options)
    : vehicle_(vehicle),
      spec_(std::move(spec)),
      options_(options),
      adapter_(vehicle),
      encoder_(options.gcsSystemId, options.gcsComponentId) {}

MavlinkTelemetrySource::~MavlinkTelemetrySource() {
    stop();
}

std::unique_ptr<MavlinkTelemetrySource> MavlinkTelemetrySource::fromSpec(
    const std::string& spec, Vehicle& vehicle, std::string& error, MavlinkSourceOptions options) {
    const link::LinkSpecResult parsed = link::parseLinkSpec(spec);
    if (!parsed) {
        error = parsed.error;
        return nullptr;
    }
    return std::make_unique<MavlinkTelemetrySource>(vehicle, *parsed.spec, options);
}

std::string MavlinkTelemetrySource::description() const {
    return link::toString(spec_);
}

bool MavlinkTelemetrySource::start(std::string& error) {
    if (running_) return true;
    std::unique_ptr<link::Link> link;
    replay_ = nullptr;
    if (spec_.kind == link::LinkKind::Replay) {
        // Opened (and indexed) here, so a missing or unreadable log is an error now rather than
        // a link that keeps retrying.
        auto file = log::TlogFile::open(spec_.path, error);
        if (!file) return false;
        auto replay = std::make_unique<link::ReplayLink>(std::move(file));
        replay_ = replay.get();
        link = std::move(replay);
    } else {
        link = link::makeLink(spec_);
    }
    if (!link) {
        error = "cannot make a link for '" + description() + "'";
        return false;
    }
    link::LinkRunnerOptions ro;
    ro.reconnectInterval = options_.reconnectInterval;
    ro.autoBaud = spec_.kind == link::LinkKind::Serial && spec_.autoBaud;
    ro.validatorFactory = link::mavlinkValidatorFactory();
    runner_ = std::make_unique<link::LinkRunner>(std::move(link), std::move(ro));
    runner_->setStats(&stats_);
    runner_->setBytesCallback([this](std::span<const std::uint8_t> b) { onBytes(b); });
    runner_->setStateCallback(
        [this](link::LinkState s, const std::string& why) { onState(s, why); });
    forwarder_.reset();
    if (!options_.forwards.empty()) {
        forwarder_ = std::make_unique<link::MavlinkForwarder>(options_.forwards);
        // A peer's frames go to the IMU as the ground station's own would (and are recorded).
        if (!forwarder_->start([this](std::span<const std::uint8_t> b) { queue(b); }, error)) {
            forwarder_.reset();
            runner_.reset();
            return false;
        }
    }
    stats_.reset();
    tap_ = std::make_unique<link::MavlinkStatsTap>(stats_);
    adapter_.reset();
    {
        std::lock_guard lock(mutex_);
        stopping_ = false;
        counters_ = {};
        failedSince_ = -1;
    }
    vehicle_.setParameterTransport(this);
    running_ = true;
    runner_->start();
    ticker_ = std::thread([this] { tickLoop(); });
    return true;
}

void MavlinkTelemetrySource::stop() {
    if (!running_.exchange(false)) return;
    {
        std::lock_guard lock(mutex_);
        stopping_ = true;
    }
    wake_.notify_all();
    if (ticker_.joinable()) ticker_.join();
    runner_->stop();
    if (forwarder_) forwarder_->stop();
    vehicle_.setParameterTransport(nullptr);
    LinkHealth h = vehicle_.linkHealth();
    h.state = LinkState::Disconnected;
    h.failure = link::LinkFailure::None;
    h.error.clear();
    h.bytesPerS = h.framesPerS = 0;
    vehicle_.setLinkHealth(h);
}

void MavlinkTelemetrySource::onState(link::LinkState state, const std::string&) {
    if (state == link::LinkState::Open) {
        // A new connection: a half frame from the old one must not join the new bytes, and the
        // vehicle may have restarted (new sequence numbers, maybe new parameters).
        tap_ = std::make_unique<link::MavlinkStatsTap>(stats_);
        adapter_.reset();
        stats_.resetSequences();
        if (forwarder_) forwarder_->resetParser();
        fetchOnFirstFrame_ = true;
        const std::shared_ptr<const ByteTap> byteTap = currentByteTap();
        if (byteTap) (*byteTap)({}, false);
        std::lock_guard lock(mutex_);
        ++counters_.connects;
    }
    publishHealth();
}

std::shared_ptr<const ByteTap> MavlinkTelemetrySource::currentByteTap() const {
    std::lock_guard lock(tapMutex_);
    return byteTap_;
}

void MavlinkTelemetrySource::setByteTap(ByteTap tap) {
    auto shared = tap ? std::make_shared<const ByteTap>(std::move(tap)) : nullptr;
    std::lock_guard lock(tapMutex_);
    byteTap_ = std::move(shared);
}

void MavlinkTelemetrySource::onBytes(std::span<const std::uint8_t> bytes) {
    const double now = monotonicSeconds();
    const std::shared_ptr<const ByteTap> byteTap = currentByteTap();
    if (byteTap) (*byteTap)(bytes, false);
    if (forwarder_) forwarder_->fromVehicle(bytes);
    tap_->feed(bytes, [&](const mavlink::Frame& frame) {
        adapter_.ingest(frame, now);
        if (fetchOnFirstFrame_ && adapter_.vehicleSystemId() != 0) {
            // The vehicle speaks (its HEARTBEAT told us its ids): ask for its parameters.
            fetchOnFirstFrame_ = false;
            targetSystem_ = adapter_.vehicleSystemId();
            targetComponent_ = adapter_.vehicleComponentId();
            fetchRequested_ = true;
            wake_.notify_all();
        }
    });
    std::lock_guard lock(mutex_);
    parserStats_ = tap_->parserStats();
}

void MavlinkTelemetrySource::tickLoop() {
    io::nameThisThread("imu-ticker");
    const auto interval = std::chrono::duration<double>(options_.tickIntervalS);
    std::unique_lock lock(mutex_);
    while (!stopping_) {
        wake_.wait_for(lock, interval, [&] { return stopping_ || fetchRequested_.load(); });
        if (stopping_) break;
        lock.unlock();
        const double now = monotonicSeconds();
        if (fetchRequested_.exchange(false)) {
            vehicle_.fetchParameters(now);
            std::lock_guard l(mutex_);
            ++counters_.parameterFetches;
        }
        vehicle_.tickParameters(now);
        // A fetch that failed (the vehicle went quiet mid-list) is tried again later.
        const bool failed = vehicle_.parameterProgress().state == FetchState::Failed;
        bool refetch = false;
        {
            std::lock_guard l(mutex_);
            if (!failed) {
                failedSince_ = -1;
            } else if (failedSince_ < 0) {
                failedSince_ = now;
            } else if (now - failedSince_ > options_.refetchAfterFailureS &&
                       runner_->state() == link::LinkState::Open) {
                failedSince_ = -1;
                refetch = true;
            }
        }
        if (refetch) fetchRequested_ = true;
        publishHealth();
        lock.lock();
    }
}

void MavlinkTelemetrySource::publishHealth() {
    const link::LinkStatsSnapshot s = stats_.snapshot();
    LinkHealth h = vehicle_.linkHealth();
    LinkObservation o;
    if (runner_) {
        o.transport = runner_->state();
        o.failure = runner_->lastFailure();
    }
    o.heartbeatAgeS = s.heartbeatAgeSeconds;
    h.state = classifyLink(o);
    h.failure = o.failure;
    h.error =
        o.transport == link::LinkState::Open || !runner_ ? std::string() : runner_->lastError();
    h.description = description();
    h.bytesPerS = s.bytesInPerSecond;
    h.framesPerS = s.framesPerSecond;
    h.lossPercent = s.lossPercent;
    h.checksumErrors = s.checksumErrors;
    vehicle_.setLinkHealth(h);
}

bool MavlinkTelemetrySource::queue(std::span<const std::uint8_t> frame) {
    const bool ok = !frame.empty() && runner_ && runner_->send(frame);
    if (ok) {
        const std::shared_ptr<const ByteTap> byteTap = currentByteTap();
        if (byteTap) (*byteTap)(frame, true);
    }
    std::lock_guard lock(mutex_);
    ++(ok ? counters_.framesSent : counters_.framesRefused);
    return ok;
}

void MavlinkTelemetrySource::sendRequestList() {
    mavlink::msg::ParamRequestList m;
    m.targetSystem = targetSystem_;
    m.targetComponent = targetComponent_;
    send(m);
}

void MavlinkTelemetrySource::sendRequestRead(uint16_t index) {
    mavlink::msg::ParamRequestRead m;
    m.targetSystem = targetSystem_;
    m.targetComponent = targetComponent_;
    m.paramIndex = static_cast<int16_t>(index);
    send(m);
}

void MavlinkTelemetrySource::sendSet(const std::string& name, float value, uint8_t type) {
    mavlink::msg::ParamSet m;
    m.targetSystem = targetSystem_;
    m.targetComponent = targetComponent_;
    m.paramId = mavlink::makeText<16>(name);
    m.paramValue = value;
    m.paramType = type;
    send(m);
}

link::LinkState MavlinkTelemetrySource::linkState() const {
    return runner_ ? runner_->state() : link::LinkState::Closed;
}

std::string MavlinkTelemetrySource::lastError() const {
    return runner_ ? runner_->lastError() : std::string();
}

link::LinkRunnerCounters MavlinkTelemetrySource::runnerCounters() const {
    return runner_ ? runner_->counters() : link::LinkRunnerCounters{};
}

std::vector<link::ForwardPeerCounters> MavlinkTelemetrySource::forwardCounters() const {
    return forwarder_ ? forwarder_->counters() : std::vector<link::ForwardPeerCounters>{};
}

MavlinkSourceCounters MavlinkTelemetrySource::counters() const {
    std::lock_guard lock(mutex_);
    return counters_;
}

mavlink::ParserStats MavlinkTelemetrySource::parserStats() const {
    std::lock_guard lock(mutex_);
    return parserStats_;
}

}  // namespace imu::vehicle
