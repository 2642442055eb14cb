#include "manifold_uv/error.h"

#include <sstream>

namespace manifold_uv {

std::string describe_offenders(const std::vector<long long>& offenders, const std::string& what,
                               std::size_t shown) {
  std::ostringstream out;
  out << what << ": " << offenders.size() << " (first: ";
  for (std::size_t i = 0; i < offenders.size() && i < shown; ++i) out << (i ? ", " : "") << offenders[i];
  if (offenders.size() > shown) out << ", ...";
  out << ")";
  return out.str();
}

}  // namespace manifold_uv
