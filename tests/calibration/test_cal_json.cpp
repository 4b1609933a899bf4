// Calibration JSON: a round trip of a real result with its raw samples, and clear errors.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>

#include "calibration/cal_json.hpp"
#include "sim/simulator.hpp"

namespace imu::calibration {
namespace {

MagCalInput tumbleInput(double seconds) {
    sim::SimConfig config;
    config.durationS = seconds;
    sim::Simulator simulator(sim::ProfileKind::Tumble, config, 42);
    MagCalInput in;
    sim::SimStep step;
    while (simulator.next(step)) {
        in.mag.push_back(step.imu.magValid ? step.imu.mag : Eigen::Vector3d::Constant(NAN));
        in.magValid.push_back(step.imu.magValid);
        in.accel.push_back(step.imu.accel);
    }
    const Eigen::Vector3d e = config.earthFieldNedUt;
    in.expected = ExpectedField{e.norm(), std::atan2(e[2], e.head<2>().norm())};
    return in;
}

TEST(CalJson, RoundTripKeepsEverything) {
    MagCalInput in = tumbleInput(20);
    in.magValid[10] = false;  // an overflow sample travels as null
    in.mag[10] = Eigen::Vector3d::Constant(NAN);
    const MagCalReport r = calibrateMagnetometer(in);
    CalibrationFile f = makeCalibrationFile(r, in, ScaleBiasSource::Diagonal);
    f.date = "2026-11-15";
    f.location = CalibrationLocation{21.0285, 105.8542, 10};
    const std::string text = writeCalibrationJson(f);
    std::printf("JSON of %zu samples: %zu bytes\n", in.mag.size(), text.size());

    const auto back = readCalibrationJson(text);
    ASSERT_TRUE(back.ok()) << back.error();
    const CalibrationFile& g = *back;
    EXPECT_EQ(g.date, "2026-11-15");
    ASSERT_TRUE(g.location);
    EXPECT_DOUBLE_EQ(g.location->latDeg, 21.0285);
    ASSERT_TRUE(g.wmm);
    EXPECT_NEAR(g.wmm->totalMicroTesla, in.expected->totalMicroTesla, 1e-8);
    EXPECT_NEAR(g.wmm->inclinationRad, in.expected->inclinationRad, 1e-9);
    EXPECT_EQ(g.chosenSource, ScaleBiasSource::Diagonal);
    EXPECT_TRUE(g.chosen.scale.isApprox(r.diagonal.model.scale, 1e-9));
    EXPECT_TRUE(g.chosen.offset.isApprox(r.diagonal.model.offset, 1e-9));
    EXPECT_EQ(g.result.verdict, toString(r.verdict));
    EXPECT_EQ(g.result.good, r.good());
    EXPECT_EQ(g.result.issues.size(), r.issues.size());
    EXPECT_EQ(g.result.usedSamples, r.usedSamples);
    EXPECT_NEAR(g.result.coverageFraction, r.coverage.coveredFraction, 1e-9);
    EXPECT_TRUE(g.result.paper.scale.isApprox(r.paper.scale, 1e-9));
    EXPECT_TRUE(g.result.ellipsoidSoftIron.isApprox(r.ellipsoid.model.softIron, 1e-9));
    EXPECT_NEAR(g.result.ellipsoidQuality.residualRmsMicroTesla,
                r.ellipsoidQuality.residualRmsMicroTesla, 1e-9);
    ASSERT_EQ(g.samples.mag.size(), in.mag.size());
    ASSERT_EQ(g.samples.accel.size(), in.accel.size());
    EXPECT_FALSE(g.samples.magValid[10]);
    for (std::size_t i = 0; i < in.mag.size(); ++i) {
        if (!in.magValid[i]) continue;
        ASSERT_TRUE(g.samples.magValid[i]) << i;
        ASSERT_LT((g.samples.mag[i] - in.mag[i]).norm(), 1e-7) << i;
        ASSERT_LT((g.samples.accel[i] - in.accel[i]).norm(), 1e-5) << i;
    }
    // Re-running the fit on the file's samples gives the same result.
    const MagCalReport again = calibrateMagnetometer(g.samples);
    EXPECT_EQ(again.verdict, r.verdict);
    EXPECT_LT((again.ellipsoid.model.offset - r.ellipsoid.model.offset).norm(), 1e-5);
}

TEST(CalJson, FileRoundTripAndMissingFile) {
    const MagCalInput in = tumbleInput(5);
    const CalibrationFile f =
        makeCalibrationFile(calibrateMagnetometer(in), in, ScaleBiasSource::Paper);
    const std::string path =
        (std::filesystem::temp_directory_path() / "calwizard_roundtrip.json").string();
    ASSERT_TRUE(writeCalibrationJsonFile(f, path));
    const auto back = readCalibrationJsonFile(path);
    ASSERT_TRUE(back.ok()) << back.error();
    EXPECT_EQ(back->samples.mag.size(), in.mag.size());
    std::filesystem::remove(path);
    const auto missing = readCalibrationJsonFile(path);
    ASSERT_FALSE(missing.ok());
    EXPECT_NE(missing.error().find("cannot open"), std::string::npos);
}

// A file in the format the hand-written writer produced before nlohmann-json (one sample per
// line, no ellipsoid message, no dip, no missing faces): it still loads, and fits again.
TEST(CalJson, LoadsAFileWrittenByTheEarlierWriter) {
    const auto f = readCalibrationJsonFile(IMU_CALIBRATION_TEST_DATA_DIR "/calibration_v1.json");
    ASSERT_TRUE(f.ok()) << f.error();
    EXPECT_EQ(f->date, "2026-11-15");
    ASSERT_TRUE(f->location);
    EXPECT_DOUBLE_EQ(f->location->lonDeg, 105.8542);
    ASSERT_TRUE(f->wmm);
    EXPECT_DOUBLE_EQ(f->wmm->totalMicroTesla, 45);
    EXPECT_EQ(f->magGain, 1);
    EXPECT_EQ(f->chosenSource, ScaleBiasSource::Diagonal);
    EXPECT_DOUBLE_EQ(f->chosen.scale.x(), 0.9431955415);
    EXPECT_DOUBLE_EQ(f->chosen.offset.z(), -30.18221123);
    EXPECT_EQ(f->result.verdict, "good");
    EXPECT_EQ(f->result.totalSamples, 600u);
    EXPECT_EQ(f->result.overflowSamples, 1u);
    EXPECT_TRUE(f->result.paperValid);
    EXPECT_EQ(f->result.ellipsoidStatus, "ok");
    EXPECT_EQ(f->result.ellipsoidMessage, "");  // not in this version's files
    EXPECT_FALSE(f->result.paperQuality.dip);
    ASSERT_EQ(f->samples.mag.size(), 600u);
    ASSERT_EQ(f->samples.accel.size(), 600u);
    EXPECT_FALSE(f->samples.magValid[17]);  // the overflow sample, null in the file
    EXPECT_DOUBLE_EQ(f->samples.mag[0].x(), 43.92816977);
    const MagCalReport again = calibrateMagnetometer(f->samples);
    EXPECT_EQ(toString(again.verdict), f->result.verdict);
    EXPECT_LT((again.diagonal.model.scale - f->chosen.scale).norm(), 1e-6);
    // Written again by the current writer it reads back the same.
    const auto back = readCalibrationJson(writeCalibrationJson(*f));
    ASSERT_TRUE(back.ok()) << back.error();
    EXPECT_EQ(back->chosen.offset, f->chosen.offset);
    EXPECT_EQ(back->samples.mag.size(), f->samples.mag.size());
}

struct Bad {
    const char* what;
    std::string text;
    const char* expect;  // in the message
};

TEST(CalJson, MalformedInputSaysWhereAndWhat) {
    const MagCalInput in = tumbleInput(2);
    const std::string good = writeCalibrationJson(
        makeCalibrationFile(calibrateMagnetometer(in), in, ScaleBiasSource::Paper));
    auto replaced = [&](const std::string& from, const std::string& to) {
        std::string s = good;
        const auto at = s.find(from);
        EXPECT_NE(at, std::string::npos) << from;
        if (at != std::string::npos) s.replace(at, from.size(), to);
        return s;
    };
    const std::vector<Bad> cases = {
        {"empty", "", "unexpected end of input"},
        {"not JSON", "hello", "line 1 column 1"},
        {"truncated", good.substr(0, good.size() / 2), "not valid JSON"},
        {"trailing text", good + "x", "after the JSON value"},
        {"array at top", "[1,2]", "$: expected an object"},
        {"other format", replaced("imustation-magcal", "something-else"), "$.format"},
        {"future version", replaced("\"version\":1", "\"version\":7"), "$.version"},
        {"S not a vector",
         replaced("\"chosen\":{\"source\":\"paper\",\"S\":[",
                  "\"chosen\":{\"source\":\"paper\",\"S\":[7,"),
         "$.chosen.S: expected an array of 3 numbers"},
        {"bad source", replaced("\"source\":\"paper\"", "\"source\":\"guess\""), "$.chosen.source"},
        {"missing result", replaced("\"result\":", "\"resultx\":"), "$.result: missing"},
        {"string for a number", replaced("\"gain\":1", "\"gain\":\"one\""),
         "$.gain: expected a number"},
        {"short sample row", replaced("\"data\":[[", "\"data\":[[1,2],["), "$.samples.data[0]"},
        {"duplicate key", replaced("\"gain\":1", "\"gain\":1,\"gain\":2"), "appears twice"},
        {"deep nesting", std::string(200, '[') + std::string(200, ']'), "nested deeper"},
        // The lexer's own words (nlohmann) for these two:
        {"bad escape", "{\"format\":\"a\\q\"}", "forbidden character after backslash"},
        {"bare NaN", replaced("\"gain\":1", "\"gain\":NaN"), "invalid literal"},
        {"number too large", replaced("\"gain\":1", "\"gain\":1e400"), "number overflow"},
        {"mag as a string", replaced("\"data\":[[", "\"data\":[[\"1\",2,3,4,5,6],["),
         "$.samples.data[0][0]: expected a number"},
    };
    for (const Bad& b : cases) {
        const auto r = readCalibrationJson(b.text);
        ASSERT_FALSE(r.ok()) << b.what;
        std::printf("%-20s -> %s\n", b.what, r.error().c_str());
        EXPECT_NE(r.error().find(b.expect), std::string::npos)
            << b.what << ": '" << r.error() << "' lacks '" << b.expect << "'";
    }
}

}  // namespace
}  // namespace imu::calibration
