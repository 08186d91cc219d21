#pragma once
// Reading HEALTH (health_t) in process tests: one metric lookup for every
// test binary, so that all of them agree on what "absent" means.
#include <gtest/gtest.h>
#include <lcm/lcm-cpp.hpp>

#include <cmath>
#include <optional>
#include <string>
#include <vector>

#include "ssm/health_t.hpp"

namespace ssm::test {

// The value of metric `name`, or nothing when `h` does not carry it (use in
// wait-until predicates, where early messages may not have it yet).
inline std::optional<double> find_metric(const ssm::health_t& h, const std::string& name) {
  // Bounded by both vectors: a hand-built message may disagree with nmetrics.
  for (std::size_t i = 0; i < h.metric_names.size() && i < h.metric_values.size(); ++i)
    if (h.metric_names[i] == name) return h.metric_values[i];
  return std::nullopt;
}

// The value of metric `name`; an absent metric fails the test (and gives NaN,
// which compares equal to nothing).
inline double metric(const ssm::health_t& h, const std::string& name) {
  if (const auto v = find_metric(h, name)) return *v;
  ADD_FAILURE() << "HEALTH from " << h.process << " has no metric " << name;
  return NAN;
}

// Collects every HEALTH message: lcm.subscribe("HEALTH", &HealthSink::on, &sink).
struct HealthSink {
  std::vector<ssm::health_t> got;
  void on(const lcm::ReceiveBuffer*, const std::string&, const ssm::health_t* h) { got.push_back(*h); }
};

}  // namespace ssm::test
