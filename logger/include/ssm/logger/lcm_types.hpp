#pragma once
// Every LCM type the tools can decode: the lcmtypes/*.lcm definitions,
// embedded in the binary at build time (so a tool never reads mismatched
// files), plus optional extra .lcm files or directories given at run time.
#include <filesystem>
#include <string>
#include <vector>

#include "ssm/logger/lcm_schema.hpp"

namespace ssm::logger {

struct LcmSource {
  std::string name;  // file name, e.g. "laser_scan_t.lcm"
  std::string text;
};

const std::vector<LcmSource>& embedded_lcm_sources();

// The embedded types, finalized. Built once.
const logger::lcm_schema::Registry& builtin_types();

// Embedded types plus every .lcm in `extra` (files, or directories read
// non-recursively). Throws logger::lcm_schema::ParseError.
logger::lcm_schema::Registry load_types(const std::vector<std::filesystem::path>& extra);

// "ssm.laser_scan_t", or empty when the fingerprint is unknown (or shared).
std::string type_name(const logger::lcm_schema::Registry& types, const uint8_t* data, std::size_t size);

}  // namespace ssm::logger
