#include "vehicle/synthetic_source.hpp"

#include <chrono>
#include <cmath>

#include "app/param_table.hpp"
#include "io/thread_name.hpp"
#include "math/euler.hpp"
#include "math/units.hpp"
#include "sensors/gy85.hpp"
#include "vehicle/clock.hpp"

namespace imu::vehicle {
namespace {

// Earth field at the default origin, NED, uT (WMM2025 at Hanoi, 2026, rounded).
const Vec3 kFieldNedUt(38.8, -1.2, 24.1);
constexpr double kDeclinationDeg = -1.74;
// Counts per unit of the GY-85 parts: ADXL345 full resolution 256 LSB/g, ITG-3205 14.375
// LSB/(deg/s), HMC5883L gain 1090 LSB/gauss (10.9 LSB/uT).
constexpr double kAccelLsbPerMps2 = gy85::adxl345::kLsbPerG / units::kStandardGravity;
constexpr double kGyroLsbPerRadps = gy85::itg3205::kLsbPerRadPerSecond;
constexpr double kMagLsbPerUt = gy85::hmc5883l::kLsbPerMicroTesla;
const Vec3 kHardIronUt(12.0, -7.0, 4.0);

// Approximate frame sizes (header + checksum + payload) for the link figures.
constexpr unsigned kAttitudeQuaternionBytes = 12 + 32;
constexpr unsigned kScaledImuBytes = 12 + 22;
constexpr unsigned kRawImuBytes = 12 + 26;
constexpr unsigned kGpsBytes = 12 + 30;

int16_t clampCount(double v) {
    return static_cast<int16_t>(std::lround(std::clamp(v, -32768.0, 32767.0)));
}

}  // namespace

SyntheticSource::SyntheticSource(Vehicle& vehicle, SyntheticSettings settings)
    : vehicle_(vehicle), settings_(settings), rng_(settings.seed) {
    const auto add = [this](fw::app::Param param, float value) {
        ParamValueInput p;
        p.name = fw::app::paramDef(param).name;
        p.value = value;
        p.type = fw::app::paramDef(param).type;
        params_[p.name] = p;
    };
    const auto addDefault = [&](fw::app::Param param) {
        add(param, fw::app::paramDef(param).defaultValue);
    };
    // A subset of the firmware's table (MAG_DEC in degrees, east positive), with a demo iron.
    using fw::app::Param;
    add(Param::MagDec, float(kDeclinationDeg));
    add(Param::MagBx, 12.0f);
    add(Param::MagBy, -7.0f);
    add(Param::MagBz, 4.0f);
    addDefault(Param::MagSx);
    addDefault(Param::MagSy);
    addDefault(Param::MagSz);
    addDefault(Param::EkfGyrNse);
    addDefault(Param::EkfBiasRw);
    addDefault(Param::EkfAccNse);
    addDefault(Param::EkfMagNse);
    add(Param::SrAttQ, float(settings.rateHz));
    add(Param::SrScaledImu, float(settings.rateHz));
    addDefault(Param::SrGps);
    uint16_t index = 0;
    for (auto& [name, p] : params_) p.index = index++;
    for (auto& [name, p] : params_) p.count = index;
}

SyntheticSource::~SyntheticSource() {
    stop();
}

std::string SyntheticSource::description() const {
    return "synthetic " + std::to_string(int(settings_.rateHz)) + " Hz";
}

bool SyntheticSource::start(std::string& error) {
    if (running_) return true;
    if (!(settings_.rateHz > 0 && settings_.rateHz <= 10000)) {
        error = "synthetic rate must be in (0, 10000] Hz, got " + std::to_string(settings_.rateHz);
        return false;
    }
    vehicle_.setParameterTransport(this);
    running_ = true;
    startedAt_ = monotonicSeconds();
    nextGps_ = nextSlow_ = 0;
    nextText_ = 0.5;
    windowStart_ = startedAt_;
    thread_ = std::thread([this] { run(); });
    vehicle_.fetchParameters(monotonicSeconds());
    return true;
}

void SyntheticSource::stop() {
    if (!running_.exchange(false)) return;
    if (thread_.joinable()) thread_.join();
    vehicle_.setParameterTransport(nullptr);
    LinkHealth h = vehicle_.linkHealth();
    h.state = LinkState::Disconnected;
    h.bytesPerS = h.framesPerS = 0;
    vehicle_.setLinkHealth(h);
}

AttitudeInput SyntheticSource::attitudeAt(double t) {
    // Roll and pitch swing, yaw turns slowly; rates from the Euler rates (inverse of eq. 7).
    const double wr = 2 * M_PI * 0.20, wp = 2 * M_PI * 0.13, yawRate = 0.25;
    const double roll = units::degToRad(25) * std::sin(wr * t);
    const double pitch = units::degToRad(15) * std::sin(wp * t + 0.5);
    const double yaw = wrapPi(yawRate * t);
    const double rollDot = units::degToRad(25) * wr * std::cos(wr * t);
    const double pitchDot = units::degToRad(15) * wp * std::cos(wp * t + 0.5);
    AttitudeInput a;
    a.timeBootS = t;
    a.q = quat::fromEuler(roll, pitch, yaw);
    const double sr = std::sin(roll), cr = std::cos(roll), sp = std::sin(pitch),
                 cp = std::cos(pitch);
    a.bodyRate = Vec3(rollDot - yawRate * sp, pitchDot * cr + yawRate * sr * cp,
                      -pitchDot * sr + yawRate * cr * cp);
    return a;
}

void SyntheticSource::run() {
    io::nameThisThread("imu-synthetic");
    using namespace std::chrono;
    const auto period = duration<double>(1.0 / settings_.rateHz);
    auto next = steady_clock::now();
    while (running_) {
        const double now = monotonicSeconds();
        step(now - startedAt_, now);
        next += duration_cast<steady_clock::duration>(period);
        const auto wake = steady_clock::now();
        if (next < wake - milliseconds(100)) next = wake;  // fell behind: skip, never queue
        std::this_thread::sleep_until(next);
    }
}

void SyntheticSource::step(double t, double now) {
    const double n = settings_.noise;
    const AttitudeInput a = attitudeAt(t);
    vehicle_.ingest(a, now);
    const MessageField attFields[] = {{"time_boot_ms", std::round(t * 1000)},
                                      {"q1", a.q[0]},
                                      {"q2", a.q[1]},
                                      {"q3", a.q[2]},
                                      {"q4", a.q[3]},
                                      {"rollspeed", a.bodyRate[0]},
                                      {"pitchspeed", a.bodyRate[1]},
                                      {"yawspeed", a.bodyRate[2]}};
    vehicle_.messages().record(msgid::kAttitudeQuaternion, "ATTITUDE_QUATERNION", now, attFields,
                               8);

    const quat::Mat3<double> earthToBody = quat::toRotationMatrix(a.q).transpose();
    ScaledImuInput s;
    s.timeBootS = t;
    s.accel = earthToBody * Vec3(0, 0, -units::kStandardGravity);
    s.gyro = a.bodyRate;
    s.mag = earthToBody * kFieldNedUt;
    for (int i = 0; i < 3; ++i) {
        s.accel[i] += 0.03 * n * gauss_(rng_);
        s.gyro[i] += 0.002 * n * gauss_(rng_);
        s.mag[i] += 0.3 * n * gauss_(rng_);
    }
    vehicle_.ingest(s, now);
    const MessageField imuFields[] = {{"time_boot_ms", std::round(t * 1000)},
                                      {"xacc", s.accel[0] / units::kMetresPerSecond2PerMilliG},
                                      {"yacc", s.accel[1] / units::kMetresPerSecond2PerMilliG},
                                      {"zacc", s.accel[2] / units::kMetresPerSecond2PerMilliG},
                                      {"xgyro", s.gyro[0] * 1e3},
                                      {"ygyro", s.gyro[1] * 1e3},
                                      {"zgyro", s.gyro[2] * 1e3},
                                      {"xmag", s.mag[0] * units::kMilliGaussPerMicroTesla},
                                      {"ymag", s.mag[1] * units::kMilliGaussPerMicroTesla},
                                      {"zmag", s.mag[2] * units::kMilliGaussPerMicroTesla}};
    vehicle_.messages().record(msgid::kScaledImu, "SCALED_IMU", now, imuFields, 10);

    RawImuInput r;
    r.timeS = t;
    for (int i = 0; i < 3; ++i) {
        r.accel[i] = clampCount(s.accel[i] * kAccelLsbPerMps2);
        r.gyro[i] = clampCount(s.gyro[i] * kGyroLsbPerRadps);
        r.mag[i] = clampCount((s.mag[i] + kHardIronUt[i]) * kMagLsbPerUt);
    }
    vehicle_.ingest(r, now);
    const MessageField rawFields[] = {
        {"time_usec", std::round(t * 1e6)}, {"xacc", double(r.accel[0])},
        {"yacc", double(r.accel[1])},       {"zacc", double(r.accel[2])},
        {"xgyro", double(r.gyro[0])},       {"ygyro", double(r.gyro[1])},
        {"zgyro", double(r.gyro[2])},       {"xmag", double(r.mag[0])},
        {"ymag", double(r.mag[1])},         {"zmag", double(r.mag[2])}};
    vehicle_.messages().record(msgid::kRawImu, "RAW_IMU", now, rawFields, 10);

    GyroBiasInput b;
    b.timeS = t;
    b.bias = Vec3(0.004, -0.002, 0.001) * (1 - std::exp(-t / 20));
    vehicle_.ingest(b, now);
    messagesSent_ += 4;
    windowFrames_ += 3;
    windowBytes_ += kAttitudeQuaternionBytes + kScaledImuBytes + kRawImuBytes;

    if (t >= nextGps_) {
        nextGps_ += 1.0 / settings_.gpsRateHz;
        GpsInput g;
        g.timeS = std::chrono::duration<double>(std::chrono::system_clock::now().time_since_epoch())
                      .count();
        g.fixType = settings_.gpsFix ? 3 : 1;
        g.satellites = settings_.gpsFix ? 9 : 2;
        g.hdop = settings_.gpsFix ? 0.9 : -1;
        if (settings_.gpsFix) {
            const double w = 1.5 / settings_.circleRadiusM;  // 1.5 m/s around the circle
            const double north = settings_.circleRadiusM * std::sin(w * t);
            const double east = settings_.circleRadiusM * (1 - std::cos(w * t));
            const double mPerDegLat = 111132.0;
            g.latDeg = settings_.originLatDeg + north / mPerDegLat;
            g.lonDeg = settings_.originLonDeg +
                       east / (mPerDegLat * std::cos(units::degToRad(settings_.originLatDeg)));
            g.altM = settings_.originAltM + 0.5 * std::sin(0.1 * t);
            g.speedMps = 1.5;
            g.courseRad = std::atan2(std::sin(w * t), std::cos(w * t));
            if (g.courseRad < 0) g.courseRad += 2 * M_PI;
        }
        vehicle_.ingest(g, now);
        const MessageField gpsFields[] = {
            {"lat", std::round(g.latDeg * 1e7)},
            {"lon", std::round(g.lonDeg * 1e7)},
            {"alt", std::round(g.altM * 1e3)},
            {"eph", g.hdop < 0 ? 65535 : std::round(g.hdop * 100)},
            {"vel", std::round(g.speedMps * 100)},
            {"cog", std::round(g.courseRad / units::kRadPerDeg * 100)},
            {"fix_type", double(g.fixType)},
            {"satellites_visible", double(g.satellites)}};
        vehicle_.messages().record(msgid::kGpsRawInt, "GPS_RAW_INT", now, gpsFields, 8);
        ++messagesSent_;
        ++windowFrames_;
        windowBytes_ += kGpsBytes;
    }
    if (t >= nextSlow_) {
        nextSlow_ += 1.0;
        HeartbeatInput hb;
        hb.systemStatus = 4;  // MAV_STATE_ACTIVE
        vehicle_.ingest(hb, now);
        const MessageField hbFields[] = {{"type", 0},
                                         {"autopilot", 0},
                                         {"base_mode", 0},
                                         {"system_status", 4},
                                         {"mavlink_version", 3}};
        vehicle_.messages().record(msgid::kHeartbeat, "HEARTBEAT", now, hbFields, 5);
        SysStatusInput ss;
        ss.sensorsPresent = ss.sensorsEnabled = ss.sensorsHealth = 0x7 | 0x20;  // gyro acc mag gps
        ss.loadFraction = 0.31;
        vehicle_.ingest(ss, now);
        const MessageField ssFields[] = {{"onboard_control_sensors_present", double(0x27)},
                                         {"onboard_control_sensors_health", double(0x27)},
                                         {"load", 310}};
        vehicle_.messages().record(msgid::kSysStatus, "SYS_STATUS", now, ssFields, 3);
        messagesSent_ += 2;
        windowFrames_ += 2;
        windowBytes_ += 21 + 43;
        publishHealth(now);
    }
    if (t >= nextText_) {
        nextText_ += 30.0;
        StatusTextInput st;
        st.severity = 6;
        st.text = t < 1 ? "synthetic IMU started" : "EKF ok";
        vehicle_.ingest(st, now);
        const MessageField stFields[] = {{"severity", 6}};
        vehicle_.messages().record(msgid::kStatusText, "STATUSTEXT", now, stFields, 1);
    }
    serveParameters(now);
    vehicle_.tickParameters(now);
}

void SyntheticSource::publishHealth(double now) {
    const double elapsed = now - windowStart_;
    if (elapsed > 0) {
        bytesPerS_ = windowBytes_ / elapsed;
        framesPerS_ = windowFrames_ / elapsed;
    }
    windowStart_ = now;
    windowBytes_ = windowFrames_ = 0;
    LinkHealth h = vehicle_.linkHealth();
    h.state = LinkState::Connected;
    h.description = description();
    h.bytesPerS = bytesPerS_;
    h.framesPerS = framesPerS_;
    h.lossPercent = 0;
    vehicle_.setLinkHealth(h);
}

ParamValueInput SyntheticSource::paramAt(uint16_t index) const {
    for (const auto& [name, p] : params_)
        if (p.index == index) return p;
    return {};
}

void SyntheticSource::serveParameters(double now) {
    // A few answers per step, like a firmware that paces its parameter stream.
    std::deque<ParamValueInput> answers;
    {
        std::lock_guard lock(paramMutex_);
        for (int served = 0; served < 4 && !paramRequests_.empty(); ++served) {
            const int request = paramRequests_.front();
            paramRequests_.pop_front();
            if (request == -1) {
                for (const auto& [name, p] : params_) paramRequests_.push_back(p.index);
                --served;
                continue;
            }
            if (request < int(params_.size())) answers.push_back(paramAt(uint16_t(request)));
        }
    }
    for (const auto& p : answers) {
        vehicle_.ingest(p, now);
        const MessageField fields[] = {{"param_value", p.value},
                                       {"param_count", double(p.count)},
                                       {"param_index", double(p.index)},
                                       {"param_type", double(p.type)}};
        vehicle_.messages().record(msgid::kParamValue, "PARAM_VALUE", now, fields, 4);
    }
}

void SyntheticSource::sendRequestList() {
    std::lock_guard lock(paramMutex_);
    paramRequests_.push_back(-1);
}

void SyntheticSource::sendRequestRead(uint16_t index) {
    std::lock_guard lock(paramMutex_);
    paramRequests_.push_back(index);
}

void SyntheticSource::sendSet(const std::string& name, float value, uint8_t type) {
    std::lock_guard lock(paramMutex_);
    auto it = params_.find(name);
    if (it == params_.end()) return;  // unknown names get no echo, like the firmware
    it->second.value = value;
    it->second.type = type;
    paramRequests_.push_back(it->second.index);
}

}  // namespace imu::vehicle
