// SPDX-License-Identifier: AGPL-3.0-or-later
#include "certify/io/token_stream.h"

#include <cstdio>

#include "certify/io/exact_number.h"
#include "certify/io/input_error.h"

namespace bzg {

namespace {
bool is_space(char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\f' || c == '\v'; }
bool is_binary(unsigned char c) { return c < 0x20 && c != '\t' && c != '\n' && c != '\r' && c != '\f' && c != '\v'; }
}  // namespace

TokenStream::TokenStream(std::string_view text, std::string path) : path_(std::move(path)) {
  std::size_t line = 1;
  std::size_t i = 0;
  while (i < text.size()) {
    const char c = text[i];
    if (is_binary(static_cast<unsigned char>(c))) {
      char buf[8];
      std::snprintf(buf, sizeof buf, "0x%02x", static_cast<unsigned char>(c));
      fail(line, std::string("not a text file (byte ") + buf + ")");
    }
    if (c == '\n') ++line;
    if (is_space(c)) {
      ++i;
      continue;
    }
    std::size_t j = i;
    while (j < text.size() && !is_space(text[j]) && !is_binary(static_cast<unsigned char>(text[j])))
      ++j;
    tokens_.push_back(Token{text.substr(i, j - i), line});
    i = j;
  }
  last_line_ = tokens_.empty() ? 1 : tokens_.back().line;
}

const Token& TokenStream::peek() const { return tokens_[next_]; }

Token TokenStream::take() {
  if (at_end()) fail(last_line_, "unexpected end of file");
  return tokens_[next_++];
}

std::string TokenStream::rest_of_line(const Token& after) {
  std::string out;
  while (!at_end() && peek().line == after.line) {
    if (!out.empty()) out += ' ';
    out += take().text;
  }
  return out;
}

std::size_t TokenStream::line() const { return at_end() ? last_line_ : peek().line; }

mpq_class TokenStream::take_number(const std::string& what) {
  if (at_end()) fail(last_line_, "unexpected end of file: expected " + what);
  const Token t = take();
  ParsedNumber n = parse_exact_number(t.text);
  if (!n.ok) fail(t.line, what + ": " + n.error);
  return n.value;
}

long long TokenStream::take_count(const std::string& what, long long max_value) {
  if (at_end()) fail(last_line_, "unexpected end of file: expected " + what);
  const Token t = take();
  ParsedCount n = parse_count(t.text, max_value);
  if (!n.ok) fail(t.line, what + ": " + n.error);
  return n.value;
}

void TokenStream::fail(std::size_t line, const std::string& message) const {
  throw InputError(path_, line, message);
}

}  // namespace bzg
