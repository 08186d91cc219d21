#include "ssm/logger/lcm_types.hpp"

#include <algorithm>
#include <fstream>
#include <sstream>

#include "ssm/logger/lcm_json.hpp"

namespace ssm::logger {

namespace embedded {
struct Source {
  const char* name;
  const char* text;
};
extern const Source kSources[];
extern const std::size_t kSourceCount;
}  // namespace embedded

const std::vector<LcmSource>& embedded_lcm_sources() {
  static const std::vector<LcmSource> sources = [] {
    std::vector<LcmSource> out;
    for (std::size_t i = 0; i < embedded::kSourceCount; ++i)
      out.push_back({embedded::kSources[i].name, embedded::kSources[i].text});
    return out;
  }();
  return sources;
}

namespace {
void add_embedded(logger::lcm_schema::Registry& r) {
  for (const LcmSource& s : embedded_lcm_sources()) r.add_text(s.text, s.name);
}
}  // namespace

const logger::lcm_schema::Registry& builtin_types() {
  static const logger::lcm_schema::Registry registry = [] {
    logger::lcm_schema::Registry r;
    add_embedded(r);
    r.finalize();
    return r;
  }();
  return registry;
}

logger::lcm_schema::Registry load_types(const std::vector<std::filesystem::path>& extra) {
  logger::lcm_schema::Registry r;
  add_embedded(r);
  std::vector<std::filesystem::path> files;
  for (const auto& p : extra) {
    if (std::filesystem::is_directory(p)) {
      for (const auto& e : std::filesystem::directory_iterator(p))
        if (e.path().extension() == ".lcm") files.push_back(e.path());
    } else {
      files.push_back(p);
    }
  }
  std::sort(files.begin(), files.end());
  for (const auto& f : files) {
    std::ifstream in(f);
    if (!in) throw logger::lcm_schema::ParseError(f.string() + ": cannot read");
    std::stringstream ss;
    ss << in.rdbuf();
    r.add_text(ss.str(), f.string());
  }
  r.finalize();
  return r;
}

std::string type_name(const logger::lcm_schema::Registry& types, const uint8_t* data, std::size_t size) {
  const auto fp = logger::lcm_json::read_fingerprint(data, size);
  if (!fp) return {};
  const auto* s = types.find_by_fingerprint(*fp);
  return s ? s->full_name() : std::string{};
}

}  // namespace ssm::logger
