#pragma once
// Numbers as the Fortran programs of the field (WAMIT, NEMOH) print them: 1.5E+01, and with a
// double-precision exponent 1.5D+01.
#include <optional>
#include <string>

namespace hullwave {

/// The finite number the whole of `token` spells (a 'D' or 'd' exponent read as 'E'), or nothing
/// when it is not one (text, trailing characters, overflow, inf or nan).
std::optional<double> parseFortranNumber(std::string token);

} // namespace hullwave
