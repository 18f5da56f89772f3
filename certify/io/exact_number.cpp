// SPDX-License-Identifier: AGPL-3.0-or-later
#include "certify/io/exact_number.h"

#include <cctype>
#include <cstdio>

namespace bzg {

namespace {

bool is_digit(char c) { return c >= '0' && c <= '9'; }

std::size_t count_digits(std::string_view s, std::size_t pos) {
  std::size_t n = 0;
  while (pos + n < s.size() && is_digit(s[pos + n])) ++n;
  return n;
}

std::string lower(std::string_view s) {
  std::string out(s);
  for (char& c : out) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return out;
}

ParsedNumber failure(std::string_view token, const std::string& why) {
  return ParsedNumber{false, 0, why + " '" + printable_token(token) + "'"};
}

ParsedNumber parse_fraction(std::string_view token, std::size_t slash) {
  std::string_view num = token.substr(0, slash), den = token.substr(slash + 1);
  std::size_t sign = (!num.empty() && (num[0] == '+' || num[0] == '-')) ? 1 : 0;
  if (num.size() == sign || count_digits(num, sign) != num.size() - sign || den.empty() ||
      count_digits(den, 0) != den.size())
    return failure(token, "expected a number p/q, found");
  mpq_class q(mpz_class(std::string(num.substr(num[0] == '+' ? 1 : 0)), 10),
              mpz_class(std::string(den), 10));
  if (q.get_den() == 0) return failure(token, "zero denominator in");
  q.canonicalize();
  return ParsedNumber{true, q, {}};
}

}  // namespace

std::string printable_token(std::string_view token) {
  std::string out;
  for (unsigned char c : token.substr(0, 24)) {
    if (c >= 0x20 && c < 0x7f) {
      out.push_back(static_cast<char>(c));
    } else {
      char buf[5];
      std::snprintf(buf, sizeof buf, "\\x%02x", c);
      out += buf;
    }
  }
  if (token.size() > 24) out += "...";
  return out;
}

ParsedNumber parse_exact_number(std::string_view token) {
  if (token.size() > kMaxNumberLength) return failure(token, "number too long:");
  const std::string low = lower(token);
  const std::string_view unsigned_low =
      std::string_view(low).substr(!low.empty() && (low[0] == '+' || low[0] == '-'));
  if (unsigned_low == "nan") return failure(token, "NaN is not a coordinate:");
  if (unsigned_low == "inf" || unsigned_low == "infinity")
    return failure(token, "an infinity is not a coordinate:");
  if (const auto slash = token.find('/'); slash != std::string_view::npos)
    return parse_fraction(token, slash);

  std::size_t pos = 0;
  const bool negative = !token.empty() && token[0] == '-';
  if (!token.empty() && (token[0] == '+' || token[0] == '-')) ++pos;
  const std::size_t int_digits = count_digits(token, pos);
  std::string digits(token.substr(pos, int_digits));
  pos += int_digits;
  std::size_t frac_digits = 0;
  if (pos < token.size() && token[pos] == '.') {
    frac_digits = count_digits(token, pos + 1);
    digits += token.substr(pos + 1, frac_digits);
    pos += 1 + frac_digits;
  }
  if (digits.empty()) return failure(token, "expected a number, found");
  long long exponent = 0;
  if (pos < token.size() && (token[pos] == 'e' || token[pos] == 'E')) {
    std::size_t epos = pos + 1;
    const bool eneg = epos < token.size() && token[epos] == '-';
    if (epos < token.size() && (token[epos] == '+' || token[epos] == '-')) ++epos;
    const std::size_t edigits = count_digits(token, epos);
    if (edigits == 0) return failure(token, "expected a number, found");
    if (edigits > 6) return failure(token, "exponent out of range in");
    exponent = std::stoll(std::string(token.substr(epos, edigits)));
    if (eneg) exponent = -exponent;
    pos = epos + edigits;
  }
  if (pos != token.size()) return failure(token, "expected a number, found");
  if (exponent > kMaxDecimalExponent || exponent < -kMaxDecimalExponent)
    return failure(token, "exponent out of range (|e| <= 1000) in");

  mpz_class mantissa(digits, 10);
  if (negative) mantissa = -mantissa;
  const long long shift = exponent - static_cast<long long>(frac_digits);
  mpz_class power;
  mpz_ui_pow_ui(power.get_mpz_t(), 10, static_cast<unsigned long>(shift < 0 ? -shift : shift));
  mpq_class value = shift >= 0 ? mpq_class(mantissa * power) : mpq_class(mantissa, power);
  value.canonicalize();
  return ParsedNumber{true, value, {}};
}

ParsedCount parse_count(std::string_view token, long long max_value) {
  ParsedCount out;
  const std::string shown = printable_token(token);
  if (token.empty() || count_digits(token, 0) != token.size()) {
    out.error = "expected a non-negative integer, found '";
    out.error.append(shown).append("'");
  } else if (token.size() > 18 || std::stoll(std::string(token)) > max_value) {
    out.error = "'";
    out.error.append(shown).append("' exceeds the supported maximum ");
    out.error.append(std::to_string(max_value));
  } else {
    out.ok = true;
    out.value = std::stoll(std::string(token));
  }
  return out;
}

}  // namespace bzg
