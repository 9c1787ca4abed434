// SessionSinks for tests: one that counts what it gets, one that blocks (a
// wedged serial link) until released, one that writes to a FakeSerialPort.
#pragma once

#include <atomic>
#include <chrono>
#include <thread>

#include "app/device/session_sink.hpp"
#include "drivers/serial/fake_serial_port.hpp"

namespace stridecam::device::testing {

class CountingSink : public SessionSink {
 public:
  void on_session_start(const SessionStartInfo&) override { ++starts; }
  void on_frame(const FrameResult& r) override {
    ++frames;
    last_sequence = r.sequence;
    if (r.valid) ++valid;
  }
  void on_event(const DeviceEvent& e) override {
    ++events;
    event_seen[static_cast<int>(e.kind)] = true;
  }
  void on_status(const PipelineCounters&) override { ++statuses; }
  void on_session_end(const SessionSummary&) override { ++ends; }
  void on_gait_event(const GaitEvent&) override { ++gait_events; }
  void on_stride(const Stride&) override { ++strides; }

  std::atomic<int> starts{0}, ends{0}, events{0}, statuses{0}, gait_events{0}, strides{0};
  std::atomic<std::uint64_t> frames{0}, valid{0}, last_sequence{0};
  std::atomic<bool> event_seen[16] = {};
};

// Forwards everything to another sink (the recorder) and counts what went
// through, so a test can wait until the sink's thread has handled the
// session's one-off records (files opened, the model written) before it
// measures the steady state.
class ObservedSink final : public SessionSink {
 public:
  explicit ObservedSink(SessionSink& inner) : inner_(inner) {}
  void on_session_start(const SessionStartInfo& i) override { inner_.on_session_start(i); }
  void on_frame(const FrameResult& r) override {
    inner_.on_frame(r);
    ++frames;
  }
  void on_event(const DeviceEvent& e) override { inner_.on_event(e); }
  void on_status(const PipelineCounters& c) override { inner_.on_status(c); }
  void on_session_end(const SessionSummary& s) override { inner_.on_session_end(s); }
  void on_model(std::string_view text) override {
    inner_.on_model(text);
    ++models;
  }
  void on_gait_event(const GaitEvent& e) override { inner_.on_gait_event(e); }
  void on_stride(const Stride& s) override { inner_.on_stride(s); }
  bool gave_up() const override { return inner_.gave_up(); }

  std::atomic<int> models{0};
  std::atomic<std::uint64_t> frames{0};

 private:
  SessionSink& inner_;
};

// Blocks in on_frame until release(): the link is wedged.
class BlockingSink final : public CountingSink {
 public:
  void on_frame(const FrameResult& r) override {
    CountingSink::on_frame(r);
    while (!released.load())
      std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  void release() { released = true; }
  std::atomic<bool> released{false};
};

// Writes one small record per frame to a serial port; counts refused writes.
class SerialRecordSink final : public CountingSink {
 public:
  explicit SerialRecordSink(drivers::SerialPort& port) : port_(port) {}
  void on_frame(const FrameResult& r) override {
    CountingSink::on_frame(r);
    const std::uint8_t record[8] = {static_cast<std::uint8_t>(r.sequence), 1, 2, 3, 4, 5, 6, '\n'};
    auto written = port_.write_some(record);
    if (!written || written.value() < sizeof record) ++write_failures;
  }
  std::atomic<std::uint64_t> write_failures{0};

 private:
  drivers::SerialPort& port_;
};

}  // namespace stridecam::device::testing
