// ssm_keygen: writes a new random cell key (see tools/ssm_keygen/README.md).
#include <CLI/CLI.hpp>

#include <iostream>

#include "key_gen.hpp"

int main(int argc, char** argv) {
  CLI::App app{
      "Writes a new random HMAC-SHA256 key for the cell's message authentication: 64 hex digits and a newline, "
      "in FILE created owner-only (mode 0600). An existing FILE is refused unless --force."};
  std::string file;
  bool force = false;
  app.add_option("FILE", file, "Key file to create (e.g. config/keys/cell.key)")->required();
  app.add_flag("--force", force, "Replace an existing FILE (atomically; the old key is lost)");
  CLI11_PARSE(app, argc, argv);
  try {
    if (const auto error = ssm::keygen::write_key_file(file, ssm::keygen::random_key(), force)) {
      std::cerr << "ssm_keygen: " << *error << "\n";
      return 1;
    }
  } catch (const std::exception& e) {
    std::cerr << "ssm_keygen: " << e.what() << "\n";
    return 2;
  }
  std::cerr << "ssm_keygen: wrote a new key to " << file << " (mode 0600)\n";
  return 0;
}
