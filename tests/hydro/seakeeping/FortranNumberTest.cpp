// Fortran-printed numbers (hydro/seakeeping/FortranNumber.h), the tokens of WAMIT and NEMOH files.
#include "hydro/seakeeping/FortranNumber.h"

#include <gtest/gtest.h>

namespace hullwave {
namespace {

TEST(FortranNumber, ReadsEAndDExponentsAndRefusesAnythingElse) {
  EXPECT_DOUBLE_EQ(parseFortranNumber("1.5D+01").value(), 15.0);
  EXPECT_DOUBLE_EQ(parseFortranNumber("-2.5d-3").value(), -0.0025);
  EXPECT_DOUBLE_EQ(parseFortranNumber("0.123456E+02").value(), 12.3456);
  EXPECT_DOUBLE_EQ(parseFortranNumber("7").value(), 7.0);
  for (const char* bad : {"", "abc", "1.0x", "1e400", "nan", "inf", "1.0 2.0"})
    EXPECT_FALSE(parseFortranNumber(bad).has_value()) << "'" << bad << "'";
}

} // namespace
} // namespace hullwave
