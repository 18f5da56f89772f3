// SPDX-License-Identifier: AGPL-3.0-or-later
#include <doctest/doctest.h>
#include <rapidcheck.h>

#include <string>

#include "certify/io/exact_number.h"

using namespace bzg;

namespace {
mpq_class q(long num, long den) {
  mpq_class r{mpz_class(num), mpz_class(den)};
  r.canonicalize();
  return r;
}
mpq_class parsed(const std::string& s) {
  const ParsedNumber n = parse_exact_number(s);
  REQUIRE_MESSAGE(n.ok, s << ": " << n.error);
  return n.value;
}
}  // namespace

TEST_CASE("decimals are read as the rationals they denote") {
  CHECK(parsed("0.1") == q(1, 10));
  CHECK(parsed("1e-3") == q(1, 1000));
  CHECK(parsed("-2.5E+2") == -250);
  CHECK(parsed(".5") == q(1, 2));
  CHECK(parsed("5.") == 5);
  CHECK(parsed("+7") == 7);
  CHECK(parsed("0.784") == q(98, 125));
  CHECK(parsed("1.4375") == q(23, 16));
  CHECK(parsed("-0") == 0);
  CHECK(parsed("3/6") == q(1, 2));
  CHECK(parsed("-4/10") == q(-2, 5));
  CHECK(parsed("1e1000") > 0);
  // 0.1 is not the double 0.1 = 3602879701896397/36028797018963968.
  CHECK(parsed("0.1") != mpq_class(0.1));
}

TEST_CASE("non-numbers are rejected with a reason that names the token") {
  for (const char* bad : {"nan", "NaN", "-nan", "inf", "-Infinity", "+INF", "1e", "e5", "1.2.3",
                          "abc", "0x10", "1/0", "1e1001", "1e-1001", "1e9999999", "", "--1",
                          "1/-2", "/2", "1/", ".", "-", "1,5", "1e+"}) {
    const ParsedNumber n = parse_exact_number(bad);
    CHECK_MESSAGE(!n.ok, bad);
    CHECK(n.error.find('\'') != std::string::npos);
  }
  CHECK(parse_exact_number("nan").error.find("NaN") != std::string::npos);
  CHECK(parse_exact_number("1/0").error.find("zero denominator") != std::string::npos);
}

TEST_CASE("scientific notation is exact for any mantissa and exponent") {
  CHECK(rc::check("parse(a.b e k) = (a + b/10^|b|) * 10^k exactly", [] {
    const long a = *rc::gen::inRange(-100000, 100000);
    const int frac = *rc::gen::inRange(0, 1000);
    const int k = *rc::gen::inRange(-40, 41);
    char digits[8];
    std::snprintf(digits, sizeof digits, "%03d", frac);
    const std::string token = std::to_string(a) + "." + digits + "e" + std::to_string(k);
    mpz_class ten_k;
    mpz_ui_pow_ui(ten_k.get_mpz_t(), 10, static_cast<unsigned long>(k < 0 ? -k : k));
    const mpq_class mantissa = mpq_class(a) + (a < 0 ? -1 : 1) * q(frac, 1000);
    const mpq_class expected = k >= 0 ? mpq_class(mantissa * ten_k) : mpq_class(mantissa / ten_k);
    const ParsedNumber n = parse_exact_number(token);
    RC_ASSERT(n.ok);
    RC_ASSERT(n.value == expected);
  }));
}

TEST_CASE("counts are plain non-negative integers within a limit") {
  CHECK(parse_count("12", 100).ok);
  CHECK(parse_count("12", 100).value == 12);
  CHECK_FALSE(parse_count("101", 100).ok);
  CHECK_FALSE(parse_count("-1", 100).ok);
  CHECK_FALSE(parse_count("1.0", 100).ok);
  CHECK_FALSE(parse_count("99999999999999999999999", 100).ok);
  CHECK(printable_token(std::string("a\0b", 3)) == "a\\x00b");
}
