#include "sinav/base/binary_fields.h"

#include <stdexcept>

namespace sinav {

void BinaryFieldReader::choice(const Field& f, int& v, const std::vector<std::string>& names) {
  v = in_.get<int32_t>();
  if (v < 0 || v >= static_cast<int>(names.size())) {
    throw std::runtime_error(std::string("saved state is corrupt (") + f.key + " = " +
                             std::to_string(v) + ")");
  }
}

}  // namespace sinav
