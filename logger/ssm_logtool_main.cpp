// ssm_logtool: inspect (info), decode (dump), verify tags, cut and digest LCM event logs.
#include <spdlog/spdlog.h>

#include <iostream>
#include <limits>

#include "ssm/common/process.hpp"
#include "ssm/logger/lcm_types.hpp"
#include "ssm/logger/log_reader.hpp"
#include "ssm/logger/log_tools.hpp"
#include "ssm/logger/log_verify.hpp"

int main(int argc, char** argv) {
  using namespace ssm;
  CLI::App app{"Inspects LCM event logs: info, dump (JSON lines), verify (authentication tags), cut, digest."};
  app.require_subcommand(1);
  std::string file, channel, exclude, out, keys_path;
  bool json_out = false;
  std::vector<std::string> lcm_paths;
  double start_s = 0, end_s = std::numeric_limits<double>::infinity();
  std::string log_level = "warn";
  bool salvage = false;
  app.add_option("--log-level", log_level, "trace|debug|info|warn|error")->capture_default_str();
  const auto add_file = [&](CLI::App* sub) {
    sub->add_option("FILE", file, "LCM event log")->required()->check(CLI::ExistingFile);
    sub->add_flag("--salvage", salvage, "Read a corrupt log up to the first bad event instead of refusing it");
  };
  auto* info = app.add_subcommand("info", "Channels, types, counts, rates and duration");
  add_file(info);
  info->add_option("--lcm-path", lcm_paths, "Extra .lcm files or directories to recognise (repeatable)");
  auto* dump = app.add_subcommand("dump", "One JSON object per event and line (see logger/README.md)");
  add_file(dump);
  dump->add_option("--channel", channel, "Only channels whose whole name matches this regex");
  dump->add_option("--exclude", exclude, "Not the channels whose whole name matches this regex");
  dump->add_option("--start", start_s, "From this time, seconds from the log's first event");
  dump->add_option("--end", end_s, "Up to this time, seconds from the log's first event");
  dump->add_option("--lcm-path", lcm_paths, "Extra .lcm files or directories to decode (repeatable)");
  auto* verify = app.add_subcommand("verify", "Per channel: messages with a valid, no (unsigned) or a bad tag");
  add_file(verify);
  verify->add_option("--keys", keys_path, "Directory of key files (every *.key in it), or one key file")->required();
  verify->add_flag("--json", json_out, "One JSON object instead of the table");
  auto* cut = app.add_subcommand("cut", "Copy a time range into a new log");
  add_file(cut);
  cut->add_option("--start", start_s, "From this time, seconds from the log's first event (default: 0)");
  cut->add_option("--end", end_s, "Up to this time, seconds from the log's first event (default: the end)");
  cut->add_option("-o,--output", out, "New log file (never overwritten)")->required();
  cut->add_option("--channels", channel, "Only channels whose whole name matches this regex");
  cut->add_option("--exclude", exclude, "Not the channels whose whole name matches this regex");
  auto* digest = app.add_subcommand("digest", "One line per event: channel, payload size, FNV-1a 64 of the payload");
  add_file(digest);
  digest->add_option("--channels", channel, "Only channels whose whole name matches this regex");
  digest->add_option("--exclude", exclude, "Not the channels whose whole name matches this regex");
  CLI11_PARSE(app, argc, argv);
  common::setup_logging("ssm_logtool", log_level);

  try {
    std::ios::sync_with_stdio(false);
    const logger::LogReader reader(file, logger::LogReader::Options{salvage});
    if (!reader.corruption().empty()) spdlog::error("{}", reader.corruption());
    if (reader.truncated_tail_bytes())
      spdlog::warn("{}: last {} bytes are a cut-off event (ignored)", file, reader.truncated_tail_bytes());
    const logger::ChannelFilter filter(channel, exclude);
    if (*info) {
      logger::print_info(std::cout, logger::log_info(reader, logger::load_types({lcm_paths.begin(), lcm_paths.end()})));
    } else if (*dump) {
      const auto st = logger::dump_log(std::cout, reader, logger::load_types({lcm_paths.begin(), lcm_paths.end()}), filter, start_s, end_s);
      std::cout.flush();
      if (st.errors) spdlog::error("{}: {} events did not decode as their type says", file, st.errors);
      if (st.unknown) spdlog::info("{}: {} events of unknown type (dumped as size and fingerprint)", file, st.unknown);
      return st.errors ? 1 : 0;
    } else if (*verify) {
      std::vector<std::string> errors;
      const logger::LoadedKeys keys = logger::load_key_dir(keys_path, errors);
      if (!errors.empty()) {
        for (const auto& e : errors) spdlog::critical("{}", e);
        return 2;
      }
      const auto report = logger::verify_log(reader, logger::builtin_types(), keys.keys);
      std::string names;
      for (const auto& f : keys.files) names += (names.empty() ? "" : ", ") + f.filename().string();
      if (!json_out) std::cout << "keys: " << keys.keys.size() << " (" << names << ")\n";
      if (json_out) logger::print_verify_json(std::cout, report, file, keys.keys.size());
      else logger::print_verify(std::cout, report);
    } else if (*cut) {
      const auto n = logger::cut_log(reader, start_s, end_s, out, filter);
      spdlog::info("wrote {} events to {}", n, out);
      std::cerr << "wrote " << n << " events to " << out << "\n";
    } else if (*digest) {
      logger::digest_log(std::cout, reader, filter);
    }
    return reader.corruption().empty() ? 0 : 1;
  } catch (const std::exception& e) {
    spdlog::critical("{}", e.what());
    return 2;
  }
}
