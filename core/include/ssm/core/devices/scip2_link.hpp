#pragma once
// SCIP 2.0 (Hokuyo URG/UST) as a ScannerLink (driver side) and a
// ScannerEmulator (device side); the codec is scip2.hpp, the subset and the
// decisions docs/scanners/scip2.md.
//
// Driver: on connect `QT` (stop whatever a previous client left running),
// `VV`, `PP`; the PP answer gives the geometry, and the link asks for an
// unlimited stream over AMIN..AMAX (`MD` or, with intensities, `ME`). Every
// scan block becomes a DeviceScan: beam i at (AMIN + i - AFRT) * 2 pi / ARES,
// ranges below DMIN or above DMAX (the devices' error codes) 0 = no echo,
// scan_time 60 / SCAN rpm. Stop `QT`. A status other than 00/99 is a device
// error; a block failing a checksum, a line length or the value count the
// echo asks for is malformed; a block cut by a disconnect is forgotten.
//
// Emulator: a device with the given geometry (ARES = round(2 pi /
// resolution), AFRT = round(-angle_min / resolution), AMIN 0, AMAX beams - 1,
// DMIN/DMAX from the range limits, SCAN = 60 x rate); answers VV, PP, BM, QT,
// TM0/1/2 and MD/ME (start, end, cluster, interval and scan count honoured),
// anything else with status 0E.
#include <memory>

#include "ssm/core/devices/scanner_emulator.hpp"
#include "ssm/core/devices/scanner_link.hpp"

namespace ssm::core::inline devices {

// `intensities`: ask for ME (distance + intensity) instead of MD.
std::unique_ptr<ScannerLink> make_scip2_link(bool intensities = false);
std::unique_ptr<ScannerEmulator> make_scip2_emulator(const EmulatedGeometry& geometry);

}  // namespace ssm::core::devices
