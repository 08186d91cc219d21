#include "ssm/core/devices/cola_a_link.hpp"

#include <utility>

#include "ssm/core/devices/cola_a.hpp"
#include "ssm/core/devices/cola_stream.hpp"

namespace ssm::core::inline devices {

namespace {

class ColaALink final : public ScannerLink {
 public:
  ScanProtocol protocol() const override { return ScanProtocol::kColaA; }
  std::vector<std::string> start() override {
    stream_.reset();
    return {cola::frame("sEN LMDscandata 1")};
  }
  void feed(std::string_view bytes) override { stream_.feed(bytes); }
  std::optional<LinkEvent> next() override {
    auto ev = stream_.next();
    if (!ev) return std::nullopt;
    if (auto* scan = std::get_if<cola::DecodedScan>(&*ev)) return LinkEvent{std::move(*scan)};
    if (auto* err = std::get_if<cola::ParseError>(&*ev)) return LinkEvent{LinkError{std::move(err->what)}};
    auto& other = std::get<cola::OtherTelegram>(*ev);
    const bool refused = other.text.rfind("sFA", 0) == 0;
    return LinkEvent{LinkAnswer{std::move(other.text), refused}};
  }
  std::string stop_request() const override { return cola::frame("sEN LMDscandata 0"); }
  LinkCounters counters() const override {
    const cola::StreamCounters s = stream_.counters();
    LinkCounters c;
    c.telegrams = s.telegrams;
    c.scans = s.scans;
    c.malformed = s.malformed;
    c.other = s.other;
    c.device_errors = s.device_errors;
    c.garbage_bytes = s.garbage_bytes;
    c.extra_echoes = s.extra_echoes;
    return c;
  }
  std::int64_t device_clock_range_us() const override { return std::int64_t{1} << 32; }

 private:
  cola::ScanStream stream_;
};

class ColaAEmulator final : public ScannerEmulator {
 public:
  explicit ColaAEmulator(const EmulatedGeometry& g) : g_(g) {}

  std::string on_bytes(std::string_view bytes) override {
    framer_.feed(bytes);
    std::string out;
    while (const auto body = framer_.next()) {
      if (*body == "sEN LMDscandata 1") {
        streaming_ = true;
        out += cola::frame("sEA LMDscandata 1");
      } else if (*body == "sEN LMDscandata 0") {
        streaming_ = false;
        out += cola::frame("sEA LMDscandata 0");
      } else {
        ++bad_requests_;
        out += cola::frame("sFA 1");
      }
    }
    return out;
  }
  bool streaming() const override { return streaming_; }
  std::uint64_t bad_requests() const override { return bad_requests_; }

  std::string scan_bytes(const EmulatedScan& s) override {
    if (!streaming_) return {};
    return cola::format_telegram(cola::emulated_telegram(g_, s));
  }

 private:
  EmulatedGeometry g_;
  cola::Framer framer_;
  bool streaming_ = false;
  std::uint64_t bad_requests_ = 0;
};

}  // namespace

std::unique_ptr<ScannerLink> make_cola_a_link() { return std::make_unique<ColaALink>(); }
std::unique_ptr<ScannerEmulator> make_cola_a_emulator(const EmulatedGeometry& geometry) {
  return std::make_unique<ColaAEmulator>(geometry);
}

}  // namespace ssm::core::devices
