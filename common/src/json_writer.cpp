#include "ssm/common/json_writer.hpp"

namespace ssm::common {

std::string json_text(const Json& j, JsonLayout layout) {
  return j.dump(layout == JsonLayout::kIndented ? 2 : -1, ' ', /*ensure_ascii=*/false,
                Json::error_handler_t::replace);
}

}  // namespace ssm::common
