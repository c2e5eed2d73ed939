#pragma once
// Number tokens of the text formats (.poly.txt, Triangle .poly): splitting and parsing.
#include <string>
#include <string_view>
#include <vector>

namespace quadra::geometry {

/// Splits a line into tokens at blanks and commas (empty tokens between commas are dropped).
/// Input: text without comment. Output: views into text.
std::vector<std::string_view> split_coordinates(std::string_view text);

/// Parses a whole token as a double (from_chars, locale independent, optional leading '+';
/// "nan"/"inf" accepted and left for validation). Throws InputError "WHERE'tok' is not a number"
/// where `where` is the "FILE:LINE: " prefix.
double parse_number(std::string_view token, const std::string& where);

/// Parses a whole token as a non-negative integer; throws InputError
/// "WHERE'tok' is not a non-negative integer".
long long parse_count(std::string_view token, const std::string& where);

}  // namespace quadra::geometry
