#pragma once
// The wire protocols a scanner may speak (scanner_driver/README.md#protocols):
// SICK CoLa-A (ASCII), SICK CoLa-B (binary), Hokuyo SCIP 2.0. A cell's scanner
// entry names its protocol (directly or through its device profile), so the
// driver and the simulator's emulation of that scanner agree.
#include <cstdint>
#include <string_view>

#include "ssm/core/base/enum_names.hpp"

namespace ssm::core::inline cell {

enum class ScanProtocol : std::uint8_t { kColaA, kColaB, kScip2 };

inline constexpr EnumNames<ScanProtocol, 3> kScanProtocolNames{{{
    {ScanProtocol::kColaA, "cola-a"},
    {ScanProtocol::kColaB, "cola-b"},
    {ScanProtocol::kScip2, "scip2"},
}}};

inline std::string_view to_string(ScanProtocol p) { return kScanProtocolNames.name(p); }

}  // namespace ssm::core::cell
