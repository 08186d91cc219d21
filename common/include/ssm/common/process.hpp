#pragma once
// Conventions every process follows: --lcm-url (else LCM_DEFAULT_URL),
// --config, --log-level, clean shutdown on SIGINT/SIGTERM, spdlog logging.
#include <CLI/CLI.hpp>

#include <string>

namespace ssm::common {

struct CommonOptions {
  std::string lcm_url;    // empty: LCM_DEFAULT_URL, else LCM's own default
  std::string log_level = "info";
};

// Adds --lcm-url and --log-level to `app`.
void add_common_options(CLI::App& app, CommonOptions& opts);

// The URL to hand to lcm::LCM: the flag, else $LCM_DEFAULT_URL, else "" (LCM default).
std::string resolve_lcm_url(const std::string& flag_value);

// Sets up spdlog (stderr, with the process name and level).
void setup_logging(const std::string& process_name, const std::string& level);

// Installs SIGINT/SIGTERM handlers that only set a flag.
void install_signal_handlers();
bool shutdown_requested();
void request_shutdown();  // for tests and for apps that end by themselves

}  // namespace ssm::common
