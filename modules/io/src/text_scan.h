#pragma once

#include <charconv>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <string>
#include <string_view>
#include <system_error>

namespace crass::detail {

/// Walks a text buffer line by line and counts lines from 1, for error messages.
/// A trailing '\r' (Windows line ends) is removed from each line.
class LineCursor {
public:
  explicit LineCursor(std::string_view text, std::size_t first_line = 1) : text_(text), next_line_(first_line) {}

  /// The next line, false at the end of the text.
  bool
  next(std::string_view& line)
  {
    if (pos_ >= text_.size())
      return false;
    const std::size_t end = text_.find('\n', pos_);
    const std::size_t stop = end == std::string_view::npos ? text_.size() : end;
    line = text_.substr(pos_, stop - pos_);
    if (!line.empty() && line.back() == '\r')
      line.remove_suffix(1);
    pos_ = end == std::string_view::npos ? text_.size() : end + 1;
    line_ = next_line_++;
    return true;
  }

  /// Number of the line last returned by next().
  std::size_t
  lineNumber() const
  {
    return line_;
  }

  /// Offset just past the line last returned by next().
  std::size_t
  offset() const
  {
    return pos_;
  }

private:
  std::string_view text_;
  std::size_t pos_ = 0;
  std::size_t next_line_;
  std::size_t line_ = 0;
};

constexpr bool
isBlank(char c)
{
  return c == ' ' || c == '\t' || c == '\r' || c == '\v' || c == '\f';
}

/// Splits one line into tokens at blanks (and at commas when `commas` is set).
class Tokens {
public:
  explicit Tokens(std::string_view line, bool commas = false) : line_(line), commas_(commas) {}

  bool
  next(std::string_view& token)
  {
    while (pos_ < line_.size() && isSeparator(line_[pos_]))
      ++pos_;
    if (pos_ >= line_.size())
      return false;
    const std::size_t start = pos_;
    while (pos_ < line_.size() && !isSeparator(line_[pos_]))
      ++pos_;
    token = line_.substr(start, pos_ - start);
    return true;
  }

  /// Number of tokens left, without consuming them.
  std::size_t
  remaining() const
  {
    Tokens copy = *this;
    std::size_t count = 0;
    std::string_view ignored;
    while (copy.next(ignored))
      ++count;
    return count;
  }

private:
  bool
  isSeparator(char c) const
  {
    return isBlank(c) || (commas_ && c == ',');
  }

  std::string_view line_;
  bool commas_;
  std::size_t pos_ = 0;
};

/// True when the line holds only blanks.
inline bool
isBlankLine(std::string_view line)
{
  for (char c : line)
    if (!isBlank(c))
      return false;
  return true;
}

/// Removes a leading '+', which std::from_chars does not accept.
inline std::string_view
withoutPlus(std::string_view token)
{
  if (token.size() > 1 && token[0] == '+' && token[1] != '-')
    token.remove_prefix(1);
  return token;
}

/// Parses the whole token as a double ("nan" and "inf" included); false otherwise.
inline bool
parseNumber(std::string_view token, double& value)
{
  token = withoutPlus(token);
  const auto [end, error] = std::from_chars(token.data(), token.data() + token.size(), value);
  return error == std::errc() && end == token.data() + token.size();
}

/// Parses the whole token as a float, rounding once from the decimal text, so the
/// shortest text written by std::to_chars reads back bit for bit. Values outside the
/// float range become infinity or zero, as a cast from double would give.
inline bool
parseNumber(std::string_view token, float& value)
{
  token = withoutPlus(token);
  const auto [end, error] = std::from_chars(token.data(), token.data() + token.size(), value);
  if (end != token.data() + token.size())
    return false;
  if (error == std::errc())
    return true;
  if (error != std::errc::result_out_of_range)
    return false;
  double wide = 0.0;
  if (!parseNumber(token, wide))
    return false;
  value = static_cast<float>(wide);
  return true;
}

/// Parses the whole token as an integer. A number written with a decimal point or an
/// exponent is accepted when its value is a whole number ("3.0").
inline bool
parseNumber(std::string_view token, long long& value)
{
  token = withoutPlus(token);
  const auto [end, error] = std::from_chars(token.data(), token.data() + token.size(), value);
  if (error == std::errc() && end == token.data() + token.size())
    return true;
  double wide = 0.0;
  if (!parseNumber(token, wide) || !std::isfinite(wide) || wide != std::floor(wide) || std::fabs(wide) > 9.0e15)
    return false;
  value = static_cast<long long>(wide);
  return true;
}

/// Parses the whole token as a non-negative integer that fits std::uint64_t.
inline bool
parseCount(std::string_view token, std::uint64_t& value)
{
  const auto [end, error] = std::from_chars(token.data(), token.data() + token.size(), value);
  return error == std::errc() && end == token.data() + token.size();
}

/// Quotes a token for an error message, cut short when it is long.
inline std::string
quoted(std::string_view token)
{
  constexpr std::size_t longest = 40;
  std::string text = "'";
  text += token.substr(0, longest);
  if (token.size() > longest)
    text += "...";
  return text + "'";
}

/// Appends the shortest text that reads back as exactly `value` ("nan", "inf" too).
inline void
appendNumber(std::string& out, float value)
{
  char buffer[32];
  const auto result = std::to_chars(buffer, buffer + sizeof(buffer), value);
  out.append(buffer, result.ptr);
}

inline void
appendNumber(std::string& out, double value)
{
  char buffer[32];
  const auto result = std::to_chars(buffer, buffer + sizeof(buffer), value);
  out.append(buffer, result.ptr);
}

inline void
appendNumber(std::string& out, long long value)
{
  char buffer[24];
  const auto result = std::to_chars(buffer, buffer + sizeof(buffer), value);
  out.append(buffer, result.ptr);
}

} // namespace crass::detail
