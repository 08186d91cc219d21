#include "ssm/logger/recorder.hpp"

#include <spdlog/spdlog.h>

#include <pthread.h>
#include <sched.h>

#include <chrono>

#include "ssm/logger/lcm_json.hpp"
#include "ssm/logger/lcm_types.hpp"

namespace ssm::logger {

Recorder::Recorder(lcm::LCM& lcm, const common::Clock& clock, RecorderOptions options)
    : lcm_(lcm),
      clock_(clock),
      opts_(std::move(options)),
      filter_(opts_.channels, opts_.exclude),
      queue_(opts_.queue_events, opts_.queue_bytes),
      writer_(std::make_unique<LogWriter>(opts_.output, opts_.split_bytes)),
      health_(lcm, "ssm_logger", opts_.output.filename().string(), opts_.health_rate_hz) {
  sub_ = lcm_.subscribe(".*", &Recorder::on_message, this);
  // LCM's own per-subscription queue (default 30) sits before our handler:
  // make it as deep as ours so bursts are absorbed, not dropped unseen.
  sub_->setQueueCapacity(static_cast<int>(std::min<std::size_t>(opts_.queue_events, 1u << 30)));
  thread_ = std::thread([this] { writer_loop(); });
  spdlog::info("recording to {}", writer_->current_path().string());
}

Recorder::~Recorder() { stop(); }

void Recorder::on_message(const lcm::ReceiveBuffer* rbuf, const std::string& channel) {
  if (!filter_.accepts(channel)) {
    filtered_.fetch_add(1, std::memory_order_relaxed);
    return;
  }
  received_.fetch_add(1, std::memory_order_relaxed);
  const auto* p = static_cast<const uint8_t*>(rbuf->data);
  // Recorded whatever it holds (a log keeps what was on the wire), but
  // counted, so that HEALTH shows a sender of malformed or foreign messages.
  if (const auto fp = logger::lcm_json::read_fingerprint(p, rbuf->data_size); !fp)
    decode_errors_.fetch_add(1, std::memory_order_relaxed);
  else if (!builtin_types().find_by_fingerprint(*fp))
    unknown_type_.fetch_add(1, std::memory_order_relaxed);
  queue_.try_push(QueuedEvent{channel, rbuf->recv_utime, std::vector<uint8_t>(p, p + rbuf->data_size)});
}

void Recorder::writer_loop() {
  // The writer runs at normal priority even when the logger runs real-time
  // (receive times stay exact, the queue absorbs the delay): file I/O must
  // never preempt a real-time safety pipeline beside it.
  int policy = 0;
  sched_param param{};
  if (pthread_getschedparam(pthread_self(), &policy, &param) == 0 && (policy == SCHED_FIFO || policy == SCHED_RR)) {
    param.sched_priority = 0;
    if (pthread_setschedparam(pthread_self(), SCHED_OTHER, &param) != 0)
      spdlog::warn("ssm_logger: cannot lower the writer thread to normal scheduling");
  }
  // The flush period and the error-log rate limit are intervals: the
  // monotonic clock (steady_clock) measures them. The thread reads it
  // directly: it must flush on time even when a test drives the app's Clock by hand.
  using Steady = std::chrono::steady_clock;
  const auto flush_period = std::chrono::milliseconds(std::max(opts_.flush_ms, 1));
  auto last_flush = Steady::now();
  auto last_error_log = Steady::time_point{};
  std::deque<QueuedEvent> batch;
  bool more = true;
  while (more) {
    more = queue_.pop_all(batch, flush_period);
    for (const QueuedEvent& ev : batch) {
      try {
        writer_->write(ev.channel, ev.utime, ev.data.data(), ev.data.size());
        written_.fetch_add(1, std::memory_order_relaxed);
        bytes_written_.store(writer_->bytes(), std::memory_order_relaxed);
        parts_.store(writer_->parts(), std::memory_order_relaxed);
        if (!writer_->rotation_error().empty() && !rotation_failed_.exchange(true))
          spdlog::error("{}; no more splitting, recording on into {}", writer_->rotation_error(),
                        writer_->current_path().string());
      } catch (const WriteError& e) {
        write_errors_.fetch_add(1, std::memory_order_relaxed);
        if (Steady::now() - last_error_log > std::chrono::seconds(1)) {
          spdlog::error("{}", e.what());
          last_error_log = Steady::now();
        }
      }
    }
    batch.clear();
    if (!more || Steady::now() - last_flush >= flush_period) {
      try {
        writer_->flush();
      } catch (const WriteError& e) {
        write_errors_.fetch_add(1, std::memory_order_relaxed);
        spdlog::error("{}", e.what());
      }
      last_flush = Steady::now();
    }
  }
}

void Recorder::stop() {
  if (stopped_) return;
  stopped_ = true;
  if (sub_) lcm_.unsubscribe(sub_);
  sub_ = nullptr;
  queue_.close();
  if (thread_.joinable()) thread_.join();
  writer_.reset();  // closes the file
  const RecorderStats s = stats();
  spdlog::info("stopped: received {} written {} dropped {} write errors {} ({} bytes in {} file(s); "
               "{} too short for a fingerprint, {} of unknown type)",
               s.received, s.written, s.dropped, s.write_errors, s.bytes_written, s.parts, s.decode_errors,
               s.unknown_type);
}

RecorderStats Recorder::stats() const {
  RecorderStats s;
  s.received = received_.load();
  s.filtered = filtered_.load();
  s.written = written_.load();
  s.dropped = queue_.dropped();
  s.write_errors = write_errors_.load();
  s.bytes_written = bytes_written_.load();
  s.decode_errors = decode_errors_.load();
  s.unknown_type = unknown_type_.load();
  s.queue_depth = queue_.depth();
  s.queue_high_water = queue_.high_water();
  s.parts = parts_.load();
  s.rotation_failed = rotation_failed_.load();
  return s;
}

std::filesystem::path Recorder::current_file() const {
  return part_path(opts_.output, opts_.split_bytes > 0, parts_.load());
}

void Recorder::poll() {
  const RecorderStats s = stats();
  health_.count("received", static_cast<double>(s.received - reported_.received));
  health_.count("written", static_cast<double>(s.written - reported_.written));
  health_.count("dropped", static_cast<double>(s.dropped - reported_.dropped));
  health_.count("filtered", static_cast<double>(s.filtered - reported_.filtered));
  health_.count("write_errors", static_cast<double>(s.write_errors - reported_.write_errors));
  health_.set("queue_depth", static_cast<double>(s.queue_depth));
  health_.set("queue_high_water", static_cast<double>(s.queue_high_water));
  health_.count("decode_errors", static_cast<double>(s.decode_errors - reported_.decode_errors));
  health_.count("unknown_type", static_cast<double>(s.unknown_type - reported_.unknown_type));
  health_.set("bytes_written", static_cast<double>(s.bytes_written));
  health_.set("files", s.parts);
  health_.set("rotation_failed", s.rotation_failed ? 1.0 : 0.0);
  // The write rate's interval is measured on the monotonic clock (a wall
  // clock step would give a negative or huge rate).
  const core::TimeUs now_mono = clock_.now_mono();
  if (has_published_ && now_mono > last_publish_mono_)
    health_.set("write_mb_s", static_cast<double>(s.bytes_written - bytes_at_publish_) /
                                  core::us_to_s(now_mono - last_publish_mono_) * 1e-6);
  else
    health_.set("write_mb_s", 0.0);
  reported_ = s;
  if (s.write_errors > 0)
    health_.set_level(ssm::health_t::LEVEL_ERROR, std::to_string(s.write_errors) + " write errors");
  else if (s.rotation_failed)
    health_.set_level(ssm::health_t::LEVEL_WARN, "split failed; recording on into " + current_file().string());
  else if (s.dropped > 0)
    health_.set_level(ssm::health_t::LEVEL_WARN, std::to_string(s.dropped) + " messages dropped (queue full)");
  else
    health_.set_level(ssm::health_t::LEVEL_OK, "recording to " + current_file().string());
  if (health_.maybe_publish(clock_.now_utime(), now_mono)) {
    bytes_at_publish_ = s.bytes_written;
    last_publish_mono_ = now_mono;
    has_published_ = true;
  }
}

}  // namespace ssm::logger
