#pragma once
// Small text helpers: splitting, trimming, strict number parsing.
#include <optional>
#include <string>
#include <vector>

namespace ldt {

/// Splits `text` at every `sep` (empty fields kept).
std::vector<std::string> Split(const std::string& text, char sep);

/// Removes leading and trailing whitespace (space, tab, CR, LF).
std::string Trim(const std::string& text);

/// Parses the whole of `text` (after trimming) as a finite or non-finite double; nullopt if any
/// character is left over or the text is empty.
std::optional<double> ParseDouble(const std::string& text);

/// Parses the whole of `text` (after trimming) as a base-10 integer; nullopt otherwise.
std::optional<long long> ParseInt(const std::string& text);

/// Joins `parts` with `separator` between them ("a, b, c"); empty for no parts.
std::string Join(const std::vector<std::string>& parts, const std::string& separator);

/// Formats a double with `digits` digits after the point.
std::string FormatFixed(double value, int digits);

/// Formats a double as printf's %g (6 significant digits: "1e+300", "0.5", "30").
std::string FormatGeneral(double value);

/// The byte offset of the first byte of `text` that does not belong to a well-formed UTF-8
/// sequence (a stray continuation byte, a truncated or overlong sequence, a surrogate, a code
/// point beyond U+10FFFF), or npos when all of `text` is UTF-8.
size_t FirstInvalidUtf8(const std::string& text);

/// `text` safe inside an XML attribute or element: & < > " ' as entities.
std::string XmlEscape(const std::string& text);

}  // namespace ldt
