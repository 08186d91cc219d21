#include "event_log_sink.hpp"

#include <fcntl.h>
#include <limits.h>
#include <sys/uio.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cstring>

#include "ssm/logger/log_reader.hpp"

namespace ssm::tools {

namespace {

void put_be(uint8_t* p, uint64_t v, int bytes) {
  for (int i = bytes - 1; i >= 0; --i) {
    p[i] = static_cast<uint8_t>(v & 0xff);
    v >>= 8;
  }
}

constexpr int kMaxIov = IOV_MAX < 1024 ? IOV_MAX : 1024;

}  // namespace

EventLogSink::EventLogSink(std::filesystem::path path, Options options)
    : path_(std::move(path)), opt_(options), cur_(std::make_unique<Batch>()) {
  opt_.max_queued_batches = std::max<std::size_t>(1, opt_.max_queued_batches);
  fd_ = ::open(path_.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0644);
  if (fd_ < 0) {
    if (errno == EEXIST) throw logger::WriteError(path_.string() + ": exists; refusing to overwrite it");
    throw logger::WriteError(path_.string() + ": cannot create: " + std::strerror(errno));
  }
  cur_->arena.reserve(opt_.batch_bytes / 4);
  if (opt_.writer_thread) writer_ = std::thread([this] { writer_loop(); });
}

EventLogSink::~EventLogSink() {
  {
    std::lock_guard<std::mutex> lk(mu_);
    stop_ = true;
  }
  cv_.notify_all();
  if (writer_.joinable()) writer_.join();
  if (fd_ >= 0) ::close(fd_);
}

void EventLogSink::header(std::string_view channel, int64_t utime, std::size_t payload_bytes) {
  auto& a = cur_->arena;
  const std::size_t off = a.size();
  a.resize(off + logger::kEventHeaderBytes);
  uint8_t* h = a.data() + off;
  put_be(h, logger::kEventMagic, 4);
  put_be(h + 4, events_, 8);  // as lcm_eventlog_write_event: the event count from 0
  put_be(h + 12, static_cast<uint64_t>(utime), 8);
  put_be(h + 20, channel.size(), 4);
  put_be(h + 24, payload_bytes, 4);
  add_arena(off, logger::kEventHeaderBytes);
}

void EventLogSink::add_arena(std::size_t offset, std::size_t len) {
  auto& ps = cur_->pieces;
  if (!ps.empty() && !ps.back().external && ps.back().offset + ps.back().len == offset)
    ps.back().len += len;  // contiguous in the arena: one piece
  else
    ps.push_back({nullptr, offset, len});
}

void EventLogSink::copy(std::string_view channel, int64_t utime, const uint8_t* channel_then_payload,
                        std::size_t payload_bytes) {
  header(channel, utime, payload_bytes);
  cur_->pieces.push_back({channel_then_payload, 0, channel.size() + payload_bytes});
  end_event(logger::kEventHeaderBytes + channel.size() + payload_bytes);
}

uint8_t* EventLogSink::reserve_new(std::string_view channel, int64_t utime, std::size_t size) {
  header(channel, utime, size);
  auto& a = cur_->arena;
  pending_offset_ = a.size();
  pending_len_ = channel.size() + size;
  a.resize(pending_offset_ + pending_len_);
  std::memcpy(a.data() + pending_offset_, channel.data(), channel.size());
  return a.data() + pending_offset_ + channel.size();
}

void EventLogSink::commit_new() {
  add_arena(pending_offset_, pending_len_);
  end_event(logger::kEventHeaderBytes + pending_len_);
}

void EventLogSink::end_event(std::size_t event_bytes) {
  ++events_;
  bytes_ += event_bytes;
  cur_->bytes += event_bytes;
  // Two pieces per event at most, and writev takes kMaxIov per call: keep
  // batches to a few calls.
  if (cur_->bytes >= opt_.batch_bytes || cur_->pieces.size() + 2 > 8 * kMaxIov) seal();
}

void EventLogSink::check_error() {
  std::lock_guard<std::mutex> lk(mu_);
  if (!error_.empty()) throw logger::WriteError(error_);
}

void EventLogSink::seal() {
  if (cur_->pieces.empty() && cur_->inputs.empty()) return;
  if (!opt_.writer_thread) {
    write_batch(*cur_);
    for (auto& in : cur_->inputs) spare_inputs_.push_back(std::move(in));
    cur_->inputs.clear();
    cur_->clear();
    return;
  }
  std::unique_ptr<Batch> next;
  {
    std::unique_lock<std::mutex> lk(mu_);
    if (!error_.empty()) throw logger::WriteError(error_);
    if (in_flight_ >= opt_.max_queued_batches) {  // back-pressure: wait for the writer
      const auto t0 = std::chrono::steady_clock::now();
      cv_.wait(lk, [&] { return in_flight_ < opt_.max_queued_batches || !error_.empty(); });
      wait_s_ += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      if (!error_.empty()) throw logger::WriteError(error_);
    }
    full_.push_back(std::move(cur_));
    ++in_flight_;
    if (!free_.empty()) {
      next = std::move(free_.front());
      free_.pop_front();
    }
  }
  cv_.notify_all();
  if (!next) {
    next = std::make_unique<Batch>();
    next->arena.reserve(opt_.batch_bytes / 4);
  }
  cur_ = std::move(next);
}

void EventLogSink::end_batch_with(std::vector<uint8_t>&& buffer) {
  // Even without pieces of its own the batch goes through the queue: batches
  // sealed earlier (by size) may still point into the buffer.
  cur_->inputs.push_back(std::move(buffer));
  // Without a writer thread, writing each chunk right away copies it while
  // it is still in the cache.
  if (!opt_.writer_thread || cur_->bytes >= opt_.batch_bytes) seal();
}

std::vector<uint8_t> EventLogSink::spare_buffer() {
  std::lock_guard<std::mutex> lk(mu_);
  if (spare_inputs_.empty()) return {};
  std::vector<uint8_t> b = std::move(spare_inputs_.back());
  spare_inputs_.pop_back();
  return b;
}

void EventLogSink::write_batch(const Batch& b) {
  iovec iov[kMaxIov];
  std::size_t i = 0;
  while (i < b.pieces.size()) {
    int n = 0;
    std::size_t want = 0;
    for (; n < kMaxIov && i + static_cast<std::size_t>(n) < b.pieces.size(); ++n) {
      const Piece& p = b.pieces[i + static_cast<std::size_t>(n)];
      iov[n].iov_base = const_cast<uint8_t*>(p.external ? p.external : b.arena.data() + p.offset);
      iov[n].iov_len = p.len;
      want += p.len;
    }
    i += static_cast<std::size_t>(n);
    // writev may write less than asked (signals, quotas): go on from there.
    iovec* v = iov;
    int left = n;
    while (want > 0) {
      const ssize_t w = ::writev(fd_, v, left);
      if (w < 0) {
        if (errno == EINTR) continue;
        throw logger::WriteError(path_.string() + ": write failed: " + std::strerror(errno));
      }
      if (w == 0) throw logger::WriteError(path_.string() + ": write failed: wrote nothing");
      auto done = static_cast<std::size_t>(w);
      want -= done;
      while (left > 0 && done >= v->iov_len) {
        done -= v->iov_len;
        ++v;
        --left;
      }
      if (left > 0) {
        v->iov_base = static_cast<uint8_t*>(v->iov_base) + done;
        v->iov_len -= done;
      }
    }
  }
}

void EventLogSink::writer_loop() {
  for (;;) {
    std::unique_ptr<Batch> b;
    {
      std::unique_lock<std::mutex> lk(mu_);
      cv_.wait(lk, [&] { return stop_ || !full_.empty(); });
      if (full_.empty()) return;  // stop_ and nothing left
      b = std::move(full_.front());
      full_.pop_front();
    }
    std::string err;
    try {
      write_batch(*b);
    } catch (const logger::WriteError& e) {
      err = e.what();
    }
    b->clear();
    {
      std::lock_guard<std::mutex> lk(mu_);
      for (auto& in : b->inputs) spare_inputs_.push_back(std::move(in));
      b->inputs.clear();
      if (!err.empty() && error_.empty()) error_ = err;
      free_.push_back(std::move(b));
      --in_flight_;
    }
    cv_.notify_all();
  }
}

void EventLogSink::finish() {
  if (finished_) return;
  finished_ = true;
  seal();
  if (opt_.writer_thread) {
    {
      std::lock_guard<std::mutex> lk(mu_);
      stop_ = true;
    }
    cv_.notify_all();
    writer_.join();
  }
  check_error();
  if (::close(fd_) != 0) {
    fd_ = -1;
    throw logger::WriteError(path_.string() + ": close failed: " + std::strerror(errno));
  }
  fd_ = -1;
}

}  // namespace ssm::tools
