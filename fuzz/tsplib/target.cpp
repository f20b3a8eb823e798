// Fuzz: the TSPLIB reader on arbitrary text. It must return an instance or an Error, never crash; an
// instance's matrix must have its DIMENSION.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string_view>

#include "omnitopo/app/tsplib/tsplib.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  const auto r = omnitopo::tsplib::parse(text, "fuzz");
  if (r && r.value().matrix.size() != r.value().dimension) std::abort();
  if (!r && r.error().where.empty()) std::abort();  // errors always say where
  return 0;
}
