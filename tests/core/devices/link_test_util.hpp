#pragma once
// What the tests of every ScannerLink share.
#include <vector>

#include "ssm/core/devices/scanner_link.hpp"

namespace ssm::test {

// Every event the link has ready, in order.
inline std::vector<core::LinkEvent> drain(core::ScannerLink& link) {
  std::vector<core::LinkEvent> out;
  while (auto ev = link.next()) out.push_back(std::move(*ev));
  return out;
}

}  // namespace ssm::test
