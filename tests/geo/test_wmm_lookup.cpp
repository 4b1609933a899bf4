// Finding the model files at run time, and the errors when they are missing or the input is bad.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "geo/cof.hpp"
#include "geo/wmm.hpp"
#include "math/units.hpp"

namespace fs = std::filesystem;
using imu::geo::GeodeticPosition;
using imu::geo::WorldMagneticModel;

namespace {

fs::path freshTempDir(const std::string& tag) {
    const fs::path dir =
        fs::temp_directory_path() / ("imu_geo_" + tag + "_" + std::to_string(::getpid()));
    fs::remove_all(dir);
    fs::create_directories(dir);
    return dir;
}

bool contains(const std::string& text, const std::string& part) {
    return text.find(part) != std::string::npos;
}

TEST(WmmLookup, DefaultModelIsFoundOnTheSearchPath) {
    const auto& model = WorldMagneticModel::shared();
    ASSERT_TRUE(model.ok()) << model.error();
    EXPECT_EQ(model->name(), "wmm2025");
    EXPECT_EQ(model->description(), "World Magnetic Model 2025");
    EXPECT_DOUBLE_EQ(model->minYear(), 2025.0);
    EXPECT_DOUBLE_EQ(model->maxYear(), 2030.0);
    const auto path = WorldMagneticModel::searchPath();
    EXPECT_NE(std::find(path.begin(), path.end(), model->directory()), path.end());
    std::printf("wmm2025 loaded from %s\n", model->directory().c_str());
}

TEST(WmmLookup, SearchOrderIsNextToTheExecutableThenBuildSourceInstall) {
    ::unsetenv(imu::geo::kMagneticPathEnv);
    const auto path = WorldMagneticModel::searchPath();
    const fs::path exeDir = fs::read_symlink("/proc/self/exe").parent_path();
    const std::vector<std::string> expected = {
        (exeDir / "../share/imustation/magnetic").lexically_normal().string(),
        (exeDir / "magnetic").lexically_normal().string(),
        (exeDir / "../resources/magnetic").lexically_normal().string(),
        IMU_RESOURCE_BUILD_DIR "/magnetic",
        IMU_RESOURCE_SOURCE_DIR "/magnetic",
        IMU_RESOURCE_INSTALL_DIR "/magnetic"};
    EXPECT_EQ(path, expected);
}

TEST(WmmLookup, BuildTreeCopyLoads) {
    const fs::path dir = fs::path(IMU_RESOURCE_BUILD_DIR) / "magnetic";
    if (!fs::exists(dir / "wmm2025.wmm"))
        GTEST_SKIP() << dir << " has no model: add 'resources' to the top-level room list";
    const auto model = WorldMagneticModel::load(dir.string());
    ASSERT_TRUE(model.ok()) << model.error();
    EXPECT_EQ(model->directory(), dir.string());
}

TEST(WmmLookup, MissingModelIsAClearError) {
    const fs::path empty = freshTempDir("empty");
    const auto model = WorldMagneticModel::load(empty.string());
    ASSERT_FALSE(model.ok());
    EXPECT_TRUE(contains(model.error(), "not found")) << model.error();
    EXPECT_TRUE(contains(model.error(), empty.string())) << model.error();
    EXPECT_TRUE(contains(model.error(), "wmm2025.wmm.cof")) << model.error();

    const auto other = WorldMagneticModel::load("", "nosuchmodel");
    ASSERT_FALSE(other.ok());
    EXPECT_TRUE(contains(other.error(), "IMUSTATION_MAGNETIC_PATH")) << other.error();
    EXPECT_TRUE(contains(other.error(), "Tried:")) << other.error();
    fs::remove_all(empty);
}

TEST(WmmLookup, CorruptFilesAreAnErrorNotAnException) {
    const fs::path dir = freshTempDir("corrupt");
    const fs::path source = fs::path(IMU_RESOURCE_SOURCE_DIR) / "magnetic";
    fs::copy_file(source / "wmm2025.wmm", dir / "wmm2025.wmm");
    std::ofstream(dir / "wmm2025.wmm.cof", std::ios::binary) << "WMM2025A truncated";
    const auto model = WorldMagneticModel::load(dir.string());
    ASSERT_FALSE(model.ok());
    EXPECT_TRUE(contains(model.error(), "cannot load")) << model.error();
    fs::remove_all(dir);
}

TEST(WmmLookup, EnvironmentVariableComesFirst) {
    const fs::path dir = freshTempDir("env");
    const auto cof = imu::geo::readCofFile(IMU_RESOURCE_SOURCE_DIR "/magnetic/WMM2025.COF");
    ASSERT_TRUE(cof.ok()) << cof.error();
    ASSERT_TRUE(imu::geo::writeGeographicLibModel(*cof, dir.string(), "wmm2025").ok());
    ::setenv(imu::geo::kMagneticPathEnv, dir.c_str(), 1);
    const auto path = WorldMagneticModel::searchPath();
    const auto model = WorldMagneticModel::load();
    ::unsetenv(imu::geo::kMagneticPathEnv);
    ASSERT_FALSE(path.empty());
    EXPECT_EQ(path.front(), dir.string());
    ASSERT_TRUE(model.ok()) << model.error();
    EXPECT_EQ(model->directory(), dir.string());
    fs::remove_all(dir);
}

TEST(WmmField, OutOfRangeInputIsAnError) {
    const auto& model = WorldMagneticModel::shared();
    ASSERT_TRUE(model.ok()) << model.error();
    const GeodeticPosition hanoi{21.0285, 105.8542, 10};
    EXPECT_TRUE(model->field(hanoi, 2025.0).ok());
    EXPECT_TRUE(model->field(hanoi, 2030.0).ok());
    const auto early = model->field(hanoi, 2024.99);
    ASSERT_FALSE(early.ok());
    EXPECT_TRUE(contains(early.error(), "outside the validity")) << early.error();
    EXPECT_FALSE(model->field(hanoi, 2030.01).ok());
    EXPECT_FALSE(model->field(GeodeticPosition{90.5, 0, 0}, 2026.0).ok());
    EXPECT_FALSE(model->field(GeodeticPosition{0, 0, -5000}, 2026.0).ok());
    EXPECT_FALSE(model->field(GeodeticPosition{0, 0, 900e3}, 2026.0).ok());
    EXPECT_FALSE(model->field(GeodeticPosition{NAN, 0, 0}, 2026.0).ok());
    EXPECT_FALSE(model->field(hanoi, imu::geo::CalendarDate{2026, 2, 30}).ok());
}

TEST(WmmField, HanoiMatchesTheSensorNotes) {
    // sensors.md: Hanoi, 2026-12-13: F about 45.7 uT, I about 31.9 deg, D about -1.74 deg.
    const auto field =
        imu::geo::magneticField(GeodeticPosition{21.0285, 105.8542, 10}, {2026, 12, 13});
    ASSERT_TRUE(field.ok()) << field.error();
    EXPECT_NEAR(field->totalNt, 45700, 50);
    EXPECT_NEAR(imu::units::radToDeg(field->inclinationRad), 31.9, 0.05);
    EXPECT_NEAR(imu::units::radToDeg(field->declinationRad), -1.74, 0.01);
    EXPECT_NEAR(field->nedUt().norm(), field->totalNt * imu::units::kMicroTeslaPerNanoTesla, 1e-9);
    EXPECT_NEAR(std::hypot(field->northNt, field->eastNt), field->horizontalNt, 1e-6);
}

}  // namespace
