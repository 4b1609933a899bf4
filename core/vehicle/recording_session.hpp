#pragma once
// A .tlog recording of a MavlinkTelemetrySource: the writer, the recorder and the byte tap that
// joins them to the source (received bytes, sent frames, and the empty call at each reconnect
// that drops a partial frame). The GUI's RecordingController and `imustation-cli soak` record
// through it.
//
//   auto session = std::make_shared<RecordingSession>(options);
//   session->writer().open(path);
//   source.setByteTap(RecordingSession::tap(session));   // the tap keeps the session alive
//   ...
//   source.setByteTap({});
//   session->writer().close();
#include <memory>

#include "log/tlog_recorder.hpp"
#include "log/tlog_writer.hpp"
#include "vehicle/mavlink_telemetry_source.hpp"

namespace imu::vehicle {

class RecordingSession {
  public:
    explicit RecordingSession(log::TlogWriterOptions options = {}) : writer_(options) {}
    RecordingSession(const RecordingSession&) = delete;
    RecordingSession& operator=(const RecordingSession&) = delete;

    log::TlogWriter& writer() { return writer_; }
    const log::TlogWriter& writer() const { return writer_; }
    const log::TlogRecorder& recorder() const { return recorder_; }

    // The byte tap that records into `session`. A tap call still running when the tap is
    // removed holds its own reference; what it writes after writer().close() is dropped.
    static ByteTap tap(std::shared_ptr<RecordingSession> session);

  private:
    log::TlogWriter writer_;
    log::TlogRecorder recorder_{writer_};
};

}  // namespace imu::vehicle
