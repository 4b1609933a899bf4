#pragma once
// `imustation --bench`: drives the window with the synthetic stream at 100 Hz and 1 kHz and
// prints display frame-time percentiles and the process CPU use.
class QApplication;

namespace imu::app {

int runBench(QApplication& app, double secondsPerPhase);

}  // namespace imu::app
