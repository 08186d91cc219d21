#include "implementations.hpp"

#include "ssm/core/tracking/leg_segmentation.hpp"
#ifdef SSM_HAVE_PCL
#include "ssm/core/tracking/pcl/euclidean_clusters.hpp"
#endif

namespace ssm::tracker {

core::ClustererRegistry tracker_implementations() {
  core::ClustererRegistry r = core::core_clusterers();
#ifdef SSM_HAVE_PCL
  core::add_pcl_clusterers(r);
#endif
  return r;
}

}  // namespace ssm::tracker
