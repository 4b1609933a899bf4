#include "vehicle/soak.hpp"

#include <algorithm>
#include <cstdio>

#include "io/resident_memory.hpp"
#include "vehicle/clock.hpp"

namespace imu::vehicle {

namespace {
unsigned long long ull(std::uint64_t v) {
    return static_cast<unsigned long long>(v);
}
}  // namespace

std::string formatSoakSample(const SoakSample& s) {
    const auto stream = static_cast<long long>(s.streamS);
    char line[640];
    std::snprintf(line, sizeof line,
                  "%8.1f s  stream %lld:%02lld:%02lld (x%.1f)  RSS %.1f MB  queues: series %zu "
                  "(largest %zu), status texts %zu, host backlog %llu, recorder %llu B  "
                  "frames %llu, RAW_IMU %llu, records %llu, connects %llu  dropped %llu "
                  "(link in %llu B, out %llu B, discarded %llu B, crc %llu, gaps %llu, records "
                  "%llu, write errors %llu)  host EKF lost %llu, restarts %llu, vs firmware max "
                  "%.4f deg",
                  s.wallS, stream / 3600, stream / 60 % 60, stream % 60,
                  s.wallS > 0 ? s.streamS / s.wallS : 0.0, s.rssMb, s.seriesSamples,
                  s.largestSeries, s.statusTexts, ull(s.hostBacklog), ull(s.recorderBuffered),
                  ull(s.frames), ull(s.rawImu), ull(s.records), ull(s.connects), ull(s.dropped()),
                  ull(s.linkInboundDropped), ull(s.linkOutboundRefused), ull(s.parserDiscarded),
                  ull(s.checksumErrors), ull(s.framesLost), ull(s.recordsDropped),
                  ull(s.writeErrors), ull(s.hostLost), ull(s.hostRestarts), s.hostDifferenceMaxDeg);
    return line;
}

SoakSummary summariseSoak(const std::vector<SoakSample>& samples, double warmUpS) {
    SoakSummary r;
    if (samples.empty()) return r;
    const SoakSample& last = samples.back();
    r.wallS = last.wallS;
    r.streamS = last.streamS;
    r.rssFirstMb = samples.front().rssMb;
    r.rssWarmMb = last.rssMb;
    for (const SoakSample& s : samples)
        if (s.wallS >= warmUpS) {
            r.rssWarmMb = s.rssMb;
            break;
        }
    r.rssEndMb = last.rssMb;
    r.rssGrowthMb = r.rssEndMb - r.rssWarmMb;
    for (const SoakSample& s : samples) {
        r.rssMaxMb = std::max(r.rssMaxMb, s.rssMb);
        r.maxSeriesSamples = std::max(r.maxSeriesSamples, s.seriesSamples);
        r.maxStatusTexts = std::max(r.maxStatusTexts, s.statusTexts);
        r.maxHostBacklog = std::max(r.maxHostBacklog, s.hostBacklog);
        r.maxRecorderBuffered = std::max(r.maxRecorderBuffered, s.recorderBuffered);
    }
    r.frames = last.frames;
    r.dropped = last.dropped();
    r.hostLost = last.hostLost;
    return r;
}

std::string formatSoakSummary(const SoakSummary& s) {
    char line[512];
    std::snprintf(line, sizeof line,
                  "soak: %.1f s wall, %.2f h of stream (x%.1f), %llu frames; RSS first %.1f MB, "
                  "after warm-up %.1f MB, end %.1f MB, max %.1f MB (growth %+.2f MB); max "
                  "queues: series %zu, status texts %zu, host backlog %llu, recorder %llu B; "
                  "dropped %llu; host EKF lost %llu",
                  s.wallS, s.streamS / 3600, s.wallS > 0 ? s.streamS / s.wallS : 0.0, ull(s.frames),
                  s.rssFirstMb, s.rssWarmMb, s.rssEndMb, s.rssMaxMb, s.rssGrowthMb,
                  s.maxSeriesSamples, s.maxStatusTexts, ull(s.maxHostBacklog),
                  ull(s.maxRecorderBuffered), ull(s.dropped), ull(s.hostLost));
    return line;
}

Soak::Soak(SoakOptions options)
    : options_(std::move(options)), vehicle_(options_.seriesCapacity), host_(vehicle_) {}

Soak::~Soak() {
    stop();
}

bool Soak::start(std::string& error) {
    source_ = MavlinkTelemetrySource::fromSpec(options_.spec, vehicle_, error);
    if (!source_) return false;
    if (!options_.recordPath.empty()) {
        recording_ = std::make_shared<RecordingSession>();
        if (!recording_->writer().open(options_.recordPath)) {
            error = recording_->writer().lastError();
            recording_.reset();
            return false;
        }
        // Before start(): the stream is recorded from its first byte, as in the GUI.
        source_->setByteTap(RecordingSession::tap(recording_));
    }
    host_.setEnabled(true);
    startS_ = monotonicSeconds();
    if (!source_->start(error)) {
        stop();
        return false;
    }
    return true;
}

void Soak::tick() {
    host_.update();
    const hostekf::HostEstimatorStatus& h = host_.status();
    if (firstSampleS_ < 0 && h.samples > 0) firstSampleS_ = h.sampleTimeS;
}

SoakSample Soak::sample() const {
    SoakSample s;
    s.wallS = monotonicSeconds() - startS_;
    s.rssMb = io::residentMegabytes();
    for (const std::string& name : vehicle_.series().names()) {
        const std::size_t n = vehicle_.series().size(name);
        s.seriesSamples += n;
        s.largestSeries = std::max(s.largestSeries, n);
    }
    s.statusTexts = vehicle_.state().snapshot().statusTexts.size();
    const hostekf::HostEstimatorStatus& h = host_.status();
    if (firstSampleS_ >= 0) s.streamS = h.sampleTimeS - firstSampleS_;
    s.rawImu = h.samples;
    s.hostLost = h.lost;
    s.hostRestarts = h.restarts;
    const std::uint64_t pushed = vehicle_.rawImuTap().pushed();
    s.hostBacklog = pushed > h.samples + h.lost ? pushed - h.samples - h.lost : 0;
    s.hostDifferenceMaxDeg = h.differenceMaxDeg;
    if (source_) {
        const link::LinkStatsSnapshot l = source_->linkStats();
        s.frames = l.frames;
        s.checksumErrors = l.checksumErrors;
        s.framesLost = l.framesLost;
        const link::LinkRunnerCounters r = source_->runnerCounters();
        s.linkInboundDropped = r.inboundDropped;
        s.linkOutboundRefused = r.outboundRefused;
        s.connects = source_->counters().connects;
        s.parserDiscarded = source_->parserStats().bytesDiscarded;
    }
    if (recording_) {
        const log::TlogWriterStats w = recording_->writer().stats();
        s.recorderBuffered = w.bufferedBytes;
        s.records = w.records;
        s.recordsDropped = w.recordsDropped;
        s.writeErrors = w.writeErrors;
    }
    return s;
}

void Soak::stop() {
    if (source_) {
        source_->stop();
        source_->setByteTap({});
    }
    if (recording_) recording_->writer().close();
}

}  // namespace imu::vehicle
