// The EKF (and the baselines) never touch the heap: global operator new/delete are replaced in
// this executable and any call while the guard is armed fails the test.
#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <new>

#include "estimation/ekf.hpp"
#include "estimation/madgwick.hpp"
#include "estimation/mahony.hpp"

namespace {
std::atomic<bool> g_armed{false};
std::atomic<long> g_allocations{0};

void* allocate(std::size_t n) {
    if (g_armed.load()) ++g_allocations;
    void* p = std::malloc(n == 0 ? 1 : n);
    if (!p) std::abort();
    return p;
}
}  // namespace

void* operator new(std::size_t n) {
    return allocate(n);
}
void* operator new[](std::size_t n) {
    return allocate(n);
}
void* operator new(std::size_t n, const std::nothrow_t&) noexcept {
    return allocate(n);
}
void* operator new[](std::size_t n, const std::nothrow_t&) noexcept {
    return allocate(n);
}
void operator delete(void* p) noexcept {
    if (g_armed.load()) ++g_allocations;
    std::free(p);
}
void operator delete[](void* p) noexcept {
    if (g_armed.load()) ++g_allocations;
    std::free(p);
}
void operator delete(void* p, std::size_t) noexcept {
    if (g_armed.load()) ++g_allocations;
    std::free(p);
}
void operator delete[](void* p, std::size_t) noexcept {
    if (g_armed.load()) ++g_allocations;
    std::free(p);
}

namespace {

template <typename T>
imu::ImuSample<T> sampleAt(int k) {
    imu::ImuSample<T> s;
    s.t = T(k) * T(0.01);
    s.gyro = imu::quat::Vec3<T>(T(0.01), T(-0.02), T(0.03));
    s.accel = imu::quat::Vec3<T>(T(0.1), T(-0.2), T(-9.8));
    s.mag = imu::quat::Vec3<T>(T(38), T(-1), T(24));
    s.magValid = (k % 3) != 0;
    return s;
}

template <typename T>
long allocationsDuringRun() {
    g_allocations = 0;
    g_armed = true;
    {
        imu::Ekf<T> ekf;
        ekf.setMagneticReference(imu::quat::Vec3<T>(T(38.77), T(-1.18), T(24.15)));
        imu::Madgwick<T> madgwick;
        imu::Mahony<T> mahony;
        for (int k = 0; k < 2000; ++k) {
            const auto s = sampleAt<T>(k);
            ekf.step(s);
            madgwick.step(s);
            mahony.step(s);
        }
        ekf.predict(T(-1));
        ekf.updateGyro(imu::quat::Vec3<T>::Zero());
        ekf.updateAccel(imu::quat::Vec3<T>(T(0), T(0), T(-30)));
        ekf.updateMag(imu::quat::Vec3<T>(T(100), T(0), T(0)));
        const imu::EkfState<T> saved = ekf.state();
        ekf.setState(saved);
        volatile T sink = ekf.euler().yaw + madgwick.euler().yaw + mahony.euler().yaw;
        (void)sink;
    }
    g_armed = false;
    return g_allocations.load();
}

TEST(NoAllocation, GuardDetectsAnAllocation) {
    g_allocations = 0;
    g_armed = true;
    int* p = new int(3);
    delete p;
    g_armed = false;
    EXPECT_EQ(g_allocations.load(), 2);
}

TEST(NoAllocation, EkfAndBaselinesDouble) {
    EXPECT_EQ(allocationsDuringRun<double>(), 0);
}

TEST(NoAllocation, EkfAndBaselinesFloat) {
    EXPECT_EQ(allocationsDuringRun<float>(), 0);
}

}  // namespace
