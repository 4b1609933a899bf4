<?xml version="1.0" encoding="UTF-8"?>
<component type="desktop-application">
  <id>imustation</id>
  <metadata_license>CC0-1.0</metadata_license>
  <project_license>GPL-3.0-or-later</project_license>
  <name>imustation</name>
  <summary>Ground station for a GY-85 attitude sensor over MAVLink</summary>
  <developer_name>imustation developers</developer_name>
  <description>
    <p>
      The ground station shows what a low-cost attitude sensor streams over its serial port as MAVLink v2:
      a GY-85 board (gyro, accelerometer, magnetometer) and a u-blox GPS on a microcontroller
      running a 10-state extended Kalman filter at 100 Hz.
    </p>
    <ul>
      <li>The board in 3D, an artificial horizon, heading with the magnetic declination</li>
      <li>GPS fix, track and the World Magnetic Model field at the fix</li>
      <li>Plots of every sensor, a message inspector and a parameter editor</li>
      <li>A guided magnetometer calibration</li>
      <li>Telemetry logs (.tlog) recorded and played back</li>
      <li>A demo mode running the real firmware on a simulated board</li>
    </ul>
    <p>
      Its command-line tool, imustation-cli, does the same without a window, for scripts: link statistics, recording,
      export to CSV and GPX, EKF replay, simulation and magnetometer calibration.
    </p>
  </description>
  <launchable type="desktop-id">imustation.desktop</launchable>
  <provides>
    <binary>imustation</binary>
    <binary>imustation-cli</binary>
    <binary>imu-sitl</binary>
  </provides>
  <categories>
    <category>Science</category>
    <category>Engineering</category>
  </categories>
  <keywords>
    <keyword>IMU</keyword>
    <keyword>AHRS</keyword>
    <keyword>MAVLink</keyword>
    <keyword>magnetometer</keyword>
  </keywords>
  <content_rating type="oars-1.1"/>
  <releases>
    <release version="0.1.0" date="2026-12-16"/>
  </releases>
</component>
