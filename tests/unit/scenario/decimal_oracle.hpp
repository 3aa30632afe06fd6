#pragma once
// Test-only reference for directed decimal reading: MPFR reads the decimal text itself (not via
// libc's strtod, which the code under test uses), so the two are independent.
#include <mpfr.h>

#include <string>

namespace vtt::test {

/// The decimal `text` rounded to a double in direction `rounding` (MPFR_RNDD: the largest double
/// <= the decimal, MPFR_RNDU: the smallest double >= it; directed modes only). Reading at 64 bits
/// and then rounding to a double in the same direction is the same as one directed rounding: the
/// 64-bit grid contains every double, subnormals included (MPFR's exponent range is far wider than
/// a double's).
inline double mpfr_decimal(const std::string& text, mpfr_rnd_t rounding) {
  mpfr_t x;
  mpfr_init2(x, 64);
  char* end = nullptr;
  mpfr_strtofr(x, text.c_str(), &end, 10, rounding);
  const bool whole = end != nullptr && *end == '\0';
  const double value = mpfr_get_d(x, rounding);
  mpfr_clear(x);
  return whole ? value : -1.0e300;  // an unread tail shows as an absurd value in the test
}

/// Whether the decimal `text` is exactly a double.
inline bool exact_decimal(const std::string& text) {
  return mpfr_decimal(text, MPFR_RNDD) == mpfr_decimal(text, MPFR_RNDU);
}

}  // namespace vtt::test
