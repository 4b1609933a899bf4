// The EKF (and the baselines) never touch the heap: global operator new/delete are replaced in
// this executable and any call while the guard is armed fails the test. Eigen's own heap path
// (dynamic-size matrices, temporaries too large for the stack) calls malloc, not operator new:
// it is guarded with EIGEN_RUNTIME_NO_MALLOC, which asks Eigen to check
// set_is_malloc_allowed(false) before each allocation, and Eigen's assertion is counted here (it
// must work with NDEBUG too, so eigen_assert is this file's own, defined before any Eigen
// header; any other Eigen assertion while armed counts as well).
#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <new>

namespace {
std::atomic<long> g_eigenRefusals{0};
}  // namespace
#define EIGEN_RUNTIME_NO_MALLOC
#define eigen_assert(x)              \
    do {                             \
        if (!(x)) ++g_eigenRefusals; \
    } while (false)
#include <Eigen/Core>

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

// Arms both guards: operator new/delete counted, Eigen's malloc path refused and counted.
void arm() {
    g_allocations = 0;
    g_eigenRefusals = 0;
    g_armed = true;
    Eigen::internal::set_is_malloc_allowed(false);
}
long disarm() {
    Eigen::internal::set_is_malloc_allowed(true);
    g_armed = false;
    return g_allocations.load() + g_eigenRefusals.load();
}

template <typename T>
long allocationsDuringRun() {
    arm();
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
    return disarm();
}

TEST(NoAllocation, GuardDetectsAnAllocation) {
    arm();
    int* p = new int(3);
    delete p;
    EXPECT_EQ(disarm(), 2);
}

TEST(NoAllocation, GuardDetectsEigensMallocPath) {
    arm();
    {
        Eigen::MatrixXd m(12, 12);  // dynamic size: Eigen's aligned_malloc, not operator new
        m.setIdentity();
        volatile double sink = m(3, 3);
        (void)sink;
    }
    const long allocations = g_allocations.load();
    EXPECT_EQ(disarm(), 1);
    EXPECT_EQ(allocations, 0) << "Eigen went through malloc, which operator new never sees";
}

TEST(NoAllocation, EkfAndBaselinesDouble) {
    EXPECT_EQ(allocationsDuringRun<double>(), 0);
}

TEST(NoAllocation, EkfAndBaselinesFloat) {
    EXPECT_EQ(allocationsDuringRun<float>(), 0);
}

}  // namespace
