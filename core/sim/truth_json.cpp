#include "sim/truth_json.hpp"

#include <Eigen/LU>
#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "sensors/gy85.hpp"

namespace imu::sim {
namespace {

using Json = nlohmann::ordered_json;

// Full double precision (the truth is compared with estimates); non-finite values are null.
Json num(double v) {
    return std::isfinite(v) ? Json(v) : Json(nullptr);
}

Json vec(const quat::Vec3<double>& v) {
    return Json::array({num(v[0]), num(v[1]), num(v[2])});
}

Json mat(const quat::Mat3<double>& m) {
    return Json::array(
        {vec(m.row(0).transpose()), vec(m.row(1).transpose()), vec(m.row(2).transpose())});
}

// Throws std::runtime_error with the member's name; caught in readMagTruth.
double numberAt(const Json& v, const std::string& what) {
    if (!v.is_number()) throw std::runtime_error(what + ": expected a number");
    const double d = v.get<double>();
    if (!std::isfinite(d)) throw std::runtime_error(what + ": number out of range");
    return d;
}
quat::Vec3<double> vecAt(const Json& root, const char* key) {
    const auto it = root.find(key);
    if (it == root.end()) throw std::runtime_error(std::string(key) + ": missing");
    if (!it->is_array() || it->size() != 3)
        throw std::runtime_error(std::string(key) + ": expected an array of 3 numbers");
    quat::Vec3<double> v;
    for (int i = 0; i < 3; ++i) v[i] = numberAt((*it)[static_cast<std::size_t>(i)], key);
    return v;
}
quat::Mat3<double> matAt(const Json& root, const char* key) {
    const auto it = root.find(key);
    if (it == root.end()) throw std::runtime_error(std::string(key) + ": missing");
    const std::string what = std::string(key) + ": expected 3 rows of 3 numbers";
    if (!it->is_array() || it->size() != 3) throw std::runtime_error(what);
    quat::Mat3<double> m;
    for (std::size_t r = 0; r < 3; ++r) {
        const Json& row = (*it)[r];
        if (!row.is_array() || row.size() != 3) throw std::runtime_error(what);
        for (std::size_t c = 0; c < 3; ++c)
            m(static_cast<int>(r), static_cast<int>(c)) = numberAt(row[c], key);
    }
    return m;
}

}  // namespace

std::string truthJson(const Simulator& sim) {
    const SimConfig& c = sim.config();
    const Gy85Distortion& d = sim.sensor().distortion();
    Json j;
    j["seed"] = sim.seed();
    j["profile"] = profileName(sim.trajectory().kind());
    j["rate_hz"] = num(c.rateHz);
    j["duration_s"] = num(c.durationS);
    j["samples"] = sim.sampleCount();
    j["site"] = {{"lat_deg", num(c.profile.site.latDeg)},
                 {"lon_deg", num(c.profile.site.lonDeg)},
                 {"alt_m", num(c.profile.site.altM)}};
    j["earth_field_ned_ut"] = vec(sim.sensor().earthFieldNedUt());
    j["gyro_bias_rad_s"] = vec(d.gyroBiasRadS);
    j["gyro_bias_end_rad_s"] = vec(sim.sensor().currentGyroBias());
    j["gyro_bias_random_walk_rad_s_per_rt_s"] = num(c.sensor.gyroBiasRandomWalk);
    j["gyro_misalignment"] = mat(d.gyroMisalignment);
    j["accel_offset_m_s2"] = vec(d.accelOffset);
    j["accel_misalignment"] = mat(d.accelMisalignment);
    j["mag_model"] = "measured = soft_iron * (R^T field) + hard_iron + noise";
    j["mag_hard_iron_ut"] = vec(d.magHardIronUt);
    j["mag_soft_iron"] = mat(d.magSoftIron);
    j["mag_soft_iron_inverse"] = mat(d.magSoftIron.inverse());
    j["mag_noise_ut"] = num(c.sensor.magNoiseUt);
    j["mag_lsb_per_ut"] = num(gy85::hmc5883l::kLsbPerMicroTesla);
    Json disturbances = Json::array();
    for (const auto& m : c.sensor.magDisturbances)
        disturbances.push_back({{"start_s", num(m.startS)},
                                {"end_s", num(m.endS)},
                                {"field_ned_ut", vec(m.fieldNedUt)},
                                {"ramp_s", num(m.rampS)},
                                {"period_s", num(m.periodS)}});
    j["mag_disturbances"] = std::move(disturbances);
    j["gps_enabled"] = c.gpsEnabled || sim.trajectory().kind() == ProfileKind::Drive;
    j["gps_rate_hz"] = num(c.gps.rateHz);
    Json outages = Json::array();
    for (const auto& o : c.gps.outages)
        outages.push_back({{"start_s", num(o.startS)}, {"end_s", num(o.endS)}});
    j["gps_outages"] = std::move(outages);
    return j.dump(2) + "\n";
}

geo::Result<MagTruth> readMagTruth(std::string_view text) {
    using R = geo::Result<MagTruth>;
    try {
        const Json root = Json::parse(text.begin(), text.end());
        if (!root.is_object()) return R::failure("expected a JSON object");
        MagTruth t;
        if (const auto s = root.find("seed"); s != root.end() && s->is_number_unsigned())
            t.seed = s->get<std::uint64_t>();
        if (const auto p = root.find("profile"); p != root.end() && p->is_string())
            t.profile = p->get<std::string>();
        t.earthFieldNedUt = vecAt(root, "earth_field_ned_ut");
        t.hardIronUt = vecAt(root, "mag_hard_iron_ut");
        t.softIron = matAt(root, "mag_soft_iron");
        t.softIronInverse = matAt(root, "mag_soft_iron_inverse");
        return R::success(std::move(t));
    } catch (const nlohmann::json::exception& e) {
        return R::failure(std::string("not valid JSON: ") + e.what());
    } catch (const std::runtime_error& e) {
        return R::failure(e.what());
    }
}

geo::Result<MagTruth> readMagTruthFile(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) return geo::Result<MagTruth>::failure(path + ": cannot open");
    std::ostringstream text;
    text << in.rdbuf();
    auto r = readMagTruth(text.str());
    if (!r) return geo::Result<MagTruth>::failure(path + ": " + r.error());
    return r;
}

}  // namespace imu::sim
