// SPDX-License-Identifier: AGPL-3.0-or-later
// Whitespace-separated tokens of a text file with their line numbers, for the readers'
// one-line "FILE:LINE: message" errors. Rejects files that are not text.
#pragma once

#include <gmpxx.h>

#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

namespace bzg {

struct Token {
  std::string_view text;
  std::size_t line = 0;
};

class TokenStream {
 public:
  // Throws InputError if `text` holds bytes that do not occur in text files (NUL, controls).
  TokenStream(std::string_view text, std::string path);

  bool at_end() const { return next_ == tokens_.size(); }
  const Token& peek() const;  // precondition: !at_end()
  Token take();               // throws InputError at the end of the file
  // The rest of the current line of `after`, as tokens joined by single spaces.
  std::string rest_of_line(const Token& after);
  // Line for messages about what is (or is not) next: the next token's, or the last line.
  std::size_t line() const;

  mpq_class take_number(const std::string& what);
  long long take_count(const std::string& what, long long max_value);
  [[noreturn]] void fail(std::size_t line, const std::string& message) const;

 private:
  std::string path_;
  std::vector<Token> tokens_;
  std::size_t next_ = 0;
  std::size_t last_line_ = 1;
};

}  // namespace bzg
