#pragma once
// The EKF's accelerometer low-pass (EkfParams::accelTimeConstant): readings turned into a
// strapdown frame integrated from the gyro less the bias estimate (never corrected by the
// filter), low-pass filtered there and turned back into body axes, so linear acceleration, which
// integrates to a bounded velocity, averages out. Header-only, fixed-size, no heap.
//
// The frame turns with the bias estimate, so a bias error e turns the held content G by
// dt G x (R e) each step (R: body to strapdown frame), and the output lags the attitude by about
// tau e x g. Taken for a tilt, that lag pulls the filter's bias estimate off (tumble at 286 Hz:
// 0.4 deg/s with a 3 s window, README). So the output's dependence on the bias is followed
// through the filter too, and given to the accelerometer's model:
//   output = T(q) g + bias * b - offset,
// with `bias` = d(output)/d(b) and `offset` the same terms summed for the estimates the frame
// actually turned with (equal to bias * b while the estimate stays constant).
#include "math/quaternion.hpp"

namespace imu::ekf {

template <typename T>
struct AccelBiasModel {
    quat::Mat3<T> bias{quat::Mat3<T>::Zero()};    // m/s^2 per rad/s, body axes
    quat::Vec3<T> offset{quat::Vec3<T>::Zero()};  // m/s^2, body axes
};

template <typename T>
class StrapdownLowPass {
  public:
    using Vec3 = quat::Vec3<T>;
    using Quat = quat::Quat<T>;

    // The frame starts at `frame` (body to strapdown frame); the next reading starts the filter.
    void reset(const Quat& frame) {
        frame_ = frame;
        started_ = false;
        pendingDt_ = T(0);
        biasDt_ = T(0);
    }

    // The next reading starts the filter again (the frame is kept).
    void restart() { started_ = false; }
    bool started() const { return started_; }

    // Time predicted; the frame turns through it on the next advance().
    void addTime(T dt) { pendingDt_ += dt; }

    // Turns the frame through the time added since the last call at `rate` (rad/s, body: the
    // gyro less `bias`, or the filter's rate, which follows it).
    void advance(const Vec3& rate, const Vec3& bias) {
        if (!(pendingDt_ > T(0))) return;
        turnBy(quat::fromRotationVector<T>(Vec3(rate * pendingDt_)));
        biasDt_ += pendingDt_;
        bias_ = bias;
        pendingDt_ = T(0);
    }

    // An extra turn of the frame, body axes (a rate the last advance() missed).
    void turnBy(const Quat& d) { frame_ = quat::normalized<T>(quat::multiply(frame_, d)); }

    // One reading (m/s^2, body) with low-pass gain `gain` in (0, 1]: the filtered vector in body
    // axes. The first reading after a start holds that reading. `model` gets the dependence on
    // the bias, scaled by `coupling` (0: left out).
    Vec3 filter(const Vec3& z, T gain, T coupling, AccelBiasModel<T>& model) {
        const quat::Mat3<T> R = quat::toRotationMatrix<T>(frame_);
        const Vec3 inFrame = R * z;
        if (!started_) {
            filtered_ = inFrame;
            started_ = true;
            terms_.setZero();
        } else {
            const Vec3 used = R * bias_;
            // Plain loops: Eigen's unrolled 3x3 products cost 1 KB of the STM32's flash.
            for (int j = 0; j < 4; ++j) {
                const Vec3 turn = filtered_.cross(j < 3 ? Vec3(R.col(j)) : used);
                for (int i = 0; i < 3; ++i)
                    terms_(i, j) = (T(1) - gain) * (terms_(i, j) + biasDt_ * turn[i]);
            }
            filtered_ += gain * (inFrame - filtered_);
        }
        biasDt_ = T(0);
        for (int i = 0; i < 3; ++i) {
            T o = T(0);
            for (int l = 0; l < 3; ++l) o += R(l, i) * terms_(l, 3);
            model.offset[i] = coupling * o;
            for (int j = 0; j < 3; ++j) {
                T m = T(0);
                for (int l = 0; l < 3; ++l) m += R(l, i) * terms_(l, j);
                model.bias(i, j) = coupling * m;
            }
        }
        return R.transpose() * filtered_;
    }

    bool operator==(const StrapdownLowPass&) const = default;

  private:
    Quat frame_{quat::identity<T>()};  // strapdown frame <- body
    Vec3 filtered_{Vec3::Zero()};      // m/s^2, strapdown frame
    // Columns 0-2: d(filtered)/d(bias), strapdown frame; column 3: the same for the estimates
    // used (see the header).
    Eigen::Matrix<T, 3, 4> terms_{Eigen::Matrix<T, 3, 4>::Zero()};
    Vec3 bias_{Vec3::Zero()};  // rad/s, the estimate the frame last turned with
    T pendingDt_{0};           // s predicted, not yet turned through
    T biasDt_{0};              // s turned through since the last reading
    bool started_{false};
};

}  // namespace imu::ekf
