// Scanner: the shared, bounds-checked text cursor behind every reader.
#include "io/text_scanner.h"

#include <algorithm>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <system_error>

namespace cautery::io_detail {

namespace {

bool is_blank(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\v' || c == '\f'; }
bool is_space(char c) { return is_blank(c) || c == '\n'; }

// std::from_chars for double, general format. libc++ has it only from LLVM 20 on, and OSS-Fuzz's
// toolchain (the ClusterFuzzLite builds, libc++ 18) does not: there, strtod in the C locale on a
// token already held to from_chars's syntax (no '+', no blank, no hex float, which strtod alone
// would take).
std::from_chars_result double_from_chars(const char* first, const char* last, double& v) {
#if !defined(_LIBCPP_VERSION) || defined(__cpp_lib_to_chars)
    return std::from_chars(first, last, v, std::chars_format::general);
#else
    const std::string s(first, last);
    if (s.empty() || s[0] == '+' || is_space(s[0]) || s.find_first_of("xX") != std::string::npos)
        return {first, std::errc::invalid_argument};
    errno = 0;
    char* end = nullptr;
    v = std::strtod(s.c_str(), &end);
    const auto n = static_cast<std::size_t>(end - s.c_str());
    if (n == 0) return {first, std::errc::invalid_argument};
    // strtod's ERANGE also flags a subnormal result, which from_chars returns as a value.
    const bool out_of_range = errno == ERANGE && (std::isinf(v) || v == 0);
    return {first + n, out_of_range ? std::errc::result_out_of_range : std::errc()};
#endif
}

}  // namespace

std::string quote(std::string_view tok) {
    constexpr std::size_t kMax = 40;
    std::string out = "'";
    const std::size_t n = std::min(tok.size(), kMax);
    for (std::size_t i = 0; i < n; ++i) {
        const auto c = static_cast<unsigned char>(tok[i]);
        if (c >= 0x20 && c < 0x7f) {
            out += static_cast<char>(c);
        } else {
            static constexpr char kHex[] = "0123456789abcdef";
            out += "\\x";
            out += kHex[c >> 4];
            out += kHex[c & 15];
        }
    }
    if (tok.size() > kMax) out += "...";
    out += "'";
    return out;
}

bool iequals(std::string_view a, std::string_view b) {
    if (a.size() != b.size()) return false;
    for (std::size_t i = 0; i < a.size(); ++i) {
        char x = a[i], y = b[i];
        if (x >= 'A' && x <= 'Z') x = static_cast<char>(x - 'A' + 'a');
        if (y >= 'A' && y <= 'Z') y = static_cast<char>(y - 'A' + 'a');
        if (x != y) return false;
    }
    return true;
}

std::optional<std::uint64_t> checked_mul(std::uint64_t a, std::uint64_t b) {
    if (a != 0 && b > std::numeric_limits<std::uint64_t>::max() / a) return std::nullopt;
    return a * b;
}

Scanner::Scanner(std::string_view text, std::string name, bool hash_comments,
                 std::size_t first_line)
    : text_(text),
      name_(std::move(name)),
      hash_comments_(hash_comments),
      first_line_(first_line),
      line_(first_line),
      token_line_(first_line) {
    if (text_.starts_with("\xEF\xBB\xBF")) pos_ = 3;  // a UTF-8 byte order mark
}

std::size_t Scanner::last_line() const {
    const auto breaks = static_cast<std::size_t>(std::count(text_.begin(), text_.end(), '\n'));
    const bool partial = !text_.empty() && text_.back() != '\n';
    const std::size_t lines = breaks + (partial ? 1 : 0);
    return first_line_ + (lines == 0 ? 0 : lines - 1);
}

void Scanner::skip_blanks() {
    while (pos_ < text_.size() && is_blank(text_[pos_])) ++pos_;
    if (hash_comments_ && pos_ < text_.size() && text_[pos_] == '#') {
        while (pos_ < text_.size() && text_[pos_] != '\n') ++pos_;
    }
}

bool Scanner::at_end() {
    for (;;) {
        skip_blanks();
        if (pos_ >= text_.size()) return true;
        if (text_[pos_] != '\n') return false;
        ++pos_;
        ++line_;
    }
}

bool Scanner::at_line_end() {
    skip_blanks();
    return pos_ >= text_.size() || text_[pos_] == '\n';
}

std::string_view Scanner::take_token() {
    const std::size_t start = pos_;
    while (pos_ < text_.size() && !is_space(text_[pos_]) && !(hash_comments_ && text_[pos_] == '#'))
        ++pos_;
    token_line_ = line_;
    return text_.substr(start, pos_ - start);
}

std::string_view Scanner::token(std::string_view what) {
    if (at_end()) fail_eof(what);
    return take_token();
}

std::optional<std::string_view> Scanner::try_token() {
    if (at_end()) return std::nullopt;
    return take_token();
}

std::string_view Scanner::field(std::string_view what) {
    if (at_line_end()) fail(line_, "missing " + std::string(what));
    return take_token();
}

void Scanner::end_line(std::string_view after_what) {
    if (!at_line_end()) {
        const std::string_view extra = take_token();
        fail_here("unexpected " + quote(extra) + " after " + std::string(after_what));
    }
    if (pos_ < text_.size()) {
        ++pos_;  // the '\n'
        ++line_;
    }
}

void Scanner::skip_line() {
    while (pos_ < text_.size() && text_[pos_] != '\n') ++pos_;
    if (pos_ < text_.size()) {
        ++pos_;
        ++line_;
    }
}

std::string_view Scanner::rest_of_line() {
    const std::size_t start = pos_;
    while (pos_ < text_.size() && text_[pos_] != '\n') ++pos_;
    std::string_view line = text_.substr(start, pos_ - start);
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    if (pos_ < text_.size()) {
        ++pos_;
        ++line_;
    }
    return line;
}

void Scanner::begin_binary(std::string_view what) {
    while (pos_ < text_.size() && is_blank(text_[pos_])) ++pos_;
    if (pos_ >= text_.size()) fail_eof(what);
    if (text_[pos_] != '\n')
        fail(line_, "expected a line break before binary " + std::string(what) + ", found " +
                        quote(text_.substr(pos_, 8)));
    ++pos_;
    ++line_;
}

std::string_view Scanner::bytes(std::uint64_t n, std::string_view what) {
    if (n > remaining()) {
        fail(last_line(), "unexpected end of file in binary " + std::string(what) + " (" +
                              std::to_string(n) + " bytes needed, " + std::to_string(remaining()) +
                              " left)");
    }
    const std::string_view out = text_.substr(pos_, static_cast<std::size_t>(n));
    token_line_ = line_;
    line_ += static_cast<std::size_t>(std::count(out.begin(), out.end(), '\n'));
    pos_ += out.size();
    return out;
}

std::int64_t Scanner::parse_int(std::string_view tok, std::string_view what) const {
    std::string_view t = tok;
    if (!t.empty() && t.front() == '+') {
        t.remove_prefix(1);
        if (!t.empty() && t.front() == '-') t = {};  // "+-5"
    }
    std::int64_t v = 0;
    const auto [ptr, ec] = std::from_chars(t.data(), t.data() + t.size(), v);
    if (ec == std::errc::result_out_of_range)
        fail_here(std::string(what) + " " + quote(tok) + " is out of range");
    if (ec != std::errc() || ptr != t.data() + t.size() || t.empty())
        fail_here("bad " + std::string(what) + " " + quote(tok) + " (expected an integer)");
    return v;
}

std::uint64_t Scanner::parse_count(std::string_view tok, std::string_view what) const {
    const std::int64_t v = parse_int(tok, what);
    if (v < 0) fail_here("negative " + std::string(what) + " " + quote(tok));
    return static_cast<std::uint64_t>(v);
}

std::int32_t Scanner::parse_int32(std::string_view tok, std::string_view what) const {
    const std::int64_t v = parse_int(tok, what);
    if (v < std::numeric_limits<std::int32_t>::min() ||
        v > std::numeric_limits<std::int32_t>::max())
        fail_here(std::string(what) + " " + quote(tok) + " does not fit in 32 bits");
    return static_cast<std::int32_t>(v);
}

double Scanner::parse_double(std::string_view tok, std::string_view what) const {
    std::string_view t = tok;
    if (!t.empty() && t.front() == '+') {
        t.remove_prefix(1);
        if (!t.empty() && t.front() == '-') t = {};
    }
    double v = 0;
    const auto [ptr, ec] = double_from_chars(t.data(), t.data() + t.size(), v);
    if (ec == std::errc::result_out_of_range)
        fail_here(std::string(what) + " " + quote(tok) + " is out of range");
    if (ec != std::errc() || ptr != t.data() + t.size() || t.empty())
        fail_here("bad " + std::string(what) + " " + quote(tok) + " (expected a number)");
    if (!std::isfinite(v)) fail_here("non-finite " + std::string(what) + " " + quote(tok));
    return v;
}

void Scanner::check_fits(std::uint64_t count, std::size_t min_bytes, std::string_view what) const {
    // n items of >= min_bytes each (the last one may lack its separator).
    const std::uint64_t room = (static_cast<std::uint64_t>(remaining()) + 1) / min_bytes;
    if (count > room)
        fail_here(std::string(what) + " count " + std::to_string(count) +
                  " is more than the rest of the file can hold");
}

std::size_t Scanner::reserve_cap(std::uint64_t count, std::size_t min_bytes) const {
    const std::uint64_t room = (static_cast<std::uint64_t>(remaining()) + 1) / min_bytes;
    return static_cast<std::size_t>(std::min(count, room));
}

void Scanner::fail(std::size_t line, const std::string& problem) const {
    throw ParseError(name_, line, problem);
}

void Scanner::fail_here(const std::string& problem) const { fail(token_line_, problem); }

void Scanner::fail_eof(std::string_view what) const {
    fail(last_line(), "unexpected end of file, expected " + std::string(what));
}

}  // namespace cautery::io_detail
