#include "ssm/core/devices/cola_b_link.hpp"

#include <cmath>
#include <numbers>
#include <utility>

#include "ssm/core/devices/cola_b.hpp"

namespace ssm::core::inline devices {

namespace {

class ColaBLink final : public ScannerLink {
 public:
  ScanProtocol protocol() const override { return ScanProtocol::kColaB; }
  std::vector<std::string> start() override {
    framer_.reset();
    return {colab::frame(colab::scandata_request(true))};
  }
  void feed(std::string_view bytes) override { framer_.feed(bytes); }
  std::optional<LinkEvent> next() override {
    auto ev = framer_.next();
    if (!ev) return std::nullopt;
    if (auto* err = std::get_if<colab::FrameError>(&*ev)) return error(std::move(err->what));
    ++c_.telegrams;
    colab::Parsed p = colab::parse_payload(std::get<std::string>(*ev));
    if (auto* err = std::get_if<cola::ParseError>(&p)) return error(std::move(err->what));
    if (auto* m = std::get_if<colab::Message>(&p)) {
      ++c_.other;
      const bool refused = m->kind == "sFA";
      if (refused) ++c_.device_errors;
      return LinkEvent{LinkAnswer{m->text(), refused}};
    }
    auto decoded = cola::decode_scan(std::get<cola::ScanTelegram>(p));
    if (auto* err = std::get_if<cola::ParseError>(&decoded)) return error(std::move(err->what));
    auto& scan = std::get<DeviceScan>(decoded);
    ++c_.scans;
    c_.extra_echoes += scan.extra_echoes;
    return LinkEvent{std::move(scan)};
  }
  std::string stop_request() const override { return colab::frame(colab::scandata_request(false)); }
  LinkCounters counters() const override {
    LinkCounters c = c_;
    c.garbage_bytes = framer_.garbage_bytes();
    return c;
  }
  std::int64_t device_clock_range_us() const override { return std::int64_t{1} << 32; }

 private:
  LinkEvent error(std::string what) {
    ++c_.malformed;
    return LinkEvent{LinkError{std::move(what)}};
  }

  colab::Framer framer_;
  LinkCounters c_;
};

// SICK's "not found" class of sFA codes; what a real LMS511 answers to
// requests it does not know (the recording in tests/data/devices/sick/).
constexpr std::uint16_t kUnknownRequest = 3;

class ColaBEmulator final : public ScannerEmulator {
 public:
  explicit ColaBEmulator(const EmulatedGeometry& g) : g_(g) {}

  std::string on_bytes(std::string_view bytes) override {
    framer_.feed(bytes);
    std::string out;
    while (auto ev = framer_.next()) {
      const auto* payload = std::get_if<std::string>(&*ev);
      const colab::Parsed p = payload ? colab::parse_payload(*payload) : colab::Parsed{cola::ParseError{}};
      const auto* m = std::get_if<colab::Message>(&p);
      const std::string answer = m ? answer_to(*m) : std::string();
      if (answer.empty()) {
        ++bad_requests_;
        out += colab::frame(colab::Message{"sFA", "", std::string{'\0', static_cast<char>(kUnknownRequest)}}.payload());
      } else {
        out += colab::frame(answer);
      }
    }
    return out;
  }
  bool streaming() const override { return streaming_; }
  std::uint64_t bad_requests() const override { return bad_requests_; }

  std::string scan_bytes(const EmulatedScan& s) override {
    if (!streaming_) return {};
    return colab::frame(colab::encode_scan(cola::emulated_telegram(g_, s)));
  }

 private:
  // The answer payload, or empty for a request this emulation does not know.
  std::string answer_to(const colab::Message& m) {
    const auto answer = [](std::string kind, const colab::Message& req, std::string args) {
      return colab::Message{std::move(kind), req.name, std::move(args)}.payload();
    };
    if (m.kind == "sEN" && m.name == "LMDscandata" && m.args.size() == 1 && (m.args[0] == 0 || m.args[0] == 1)) {
      streaming_ = m.args[0] == 1;
      return answer("sEA", m, m.args);
    }
    if (m.kind == "sMN" && m.name == "SetAccessMode" && m.args.size() == 5) return answer("sAN", m, "\x01");
    if (m.kind == "sMN" && m.name == "Run" && m.args.empty()) return answer("sAN", m, "\x01");
    if (m.kind == "sRN" && m.name == "SCdevicestate" && m.args.empty()) return answer("sRA", m, "\x01");  // ready
    if (m.kind == "sRN" && m.name == "LMPscancfg" && m.args.empty()) return answer("sRA", m, scan_config());
    return {};
  }

  std::string scan_config() const {
    const auto deg4 = [](double rad) { return rad * 180.0 / std::numbers::pi * 1e4; };
    colab::ScanConfig c;
    c.scan_frequency = static_cast<std::uint32_t>(std::lround(g_.rate_hz * 100.0));
    const double last_rad = g_.angle_min_rad + g_.resolution_rad * (g_.beam_count - 1);
    c.sectors.push_back({static_cast<std::uint32_t>(std::lround(deg4(g_.resolution_rad))),
                         cola::cola_angle_from_frame_rad(g_.angle_min_rad), cola::cola_angle_from_frame_rad(last_rad)});
    return colab::encode_scan_config(c);
  }

  EmulatedGeometry g_;
  colab::Framer framer_;
  bool streaming_ = false;
  std::uint64_t bad_requests_ = 0;
};

}  // namespace

std::unique_ptr<ScannerLink> make_cola_b_link() { return std::make_unique<ColaBLink>(); }
std::unique_ptr<ScannerEmulator> make_cola_b_emulator(const EmulatedGeometry& geometry) {
  return std::make_unique<ColaBEmulator>(geometry);
}

}  // namespace ssm::core::devices
