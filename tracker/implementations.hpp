#pragma once
// Every tracker implementation this build links, by name (--impl NAME):
// `legs` from core, `pcl` from core/pcl when PCL was found.
#include "ssm/core/tracking/clustering.hpp"

namespace ssm::tracker {

core::ClustererRegistry tracker_implementations();

}  // namespace ssm::tracker
