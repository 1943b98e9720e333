#include "hydro/seakeeping/FortranNumber.h"

#include <cerrno>
#include <cmath>
#include <cstdlib>

namespace hullwave {

std::optional<double> parseFortranNumber(std::string token) {
  for (char& c : token)
    if (c == 'D' || c == 'd') c = 'E';
  char* end = nullptr;
  errno = 0;
  const double value = std::strtod(token.c_str(), &end);
  if (token.empty() || !end || *end != '\0' || errno != 0 || !std::isfinite(value)) return std::nullopt;
  return value;
}

} // namespace hullwave
