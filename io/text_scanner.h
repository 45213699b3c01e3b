// Internal: a bounds-checked cursor over an in-memory text (or mixed text/binary) file that
// the readers share. Tracks line numbers, skips blanks and optional '#' comments, parses
// numbers strictly, and turns every problem into a ParseError with the right line.
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

#include "io/parse_error.h"

namespace cautery::io_detail {

//! \brief `tok` in single quotes, shortened and with unprintable bytes escaped, for messages.
std::string quote(std::string_view tok);

//! \brief Case-insensitive ASCII equality.
bool iequals(std::string_view a, std::string_view b);

class Scanner {
   public:
    //! \brief Scans `text` (not copied: it must outlive the scanner). `name` is the file name
    //! used in errors; with `hash_comments`, '#' starts a comment running to the line end.
    //! `first_line` is the line number of the text's first byte (for scanning a slice).
    Scanner(std::string_view text, std::string name, bool hash_comments = false,
            std::size_t first_line = 1);

    [[nodiscard]] const std::string& name() const noexcept { return name_; }
    //! \brief The line at the current position.
    [[nodiscard]] std::size_t line() const noexcept { return line_; }
    //! \brief The line of the token read last.
    [[nodiscard]] std::size_t token_line() const noexcept { return token_line_; }
    [[nodiscard]] std::size_t remaining() const noexcept { return text_.size() - pos_; }
    //! \brief The byte offset of the current position in the text (for binary data errors).
    [[nodiscard]] std::size_t offset() const noexcept { return pos_; }
    //! \brief The number of the last line of the text (where end-of-file errors point).
    [[nodiscard]] std::size_t last_line() const;

    //! \brief Skips blanks, line breaks and comments; true when nothing is left.
    bool at_end();
    //! \brief Skips blanks and a comment on the current line; true at its end (or the text's).
    bool at_line_end();

    //! \brief The next token, crossing line breaks; fails at end of input ("expected WHAT").
    std::string_view token(std::string_view what);
    //! \brief The next token, crossing line breaks, or nothing at end of input.
    std::optional<std::string_view> try_token();
    //! \brief The next token on the current line; fails if the line has ended ("missing WHAT").
    std::string_view field(std::string_view what);
    //! \brief Fails if the current line holds more tokens; else moves to the next line.
    void end_line(std::string_view after_what);
    //! \brief Moves past the rest of the current line, whatever it holds.
    void skip_line();
    //! \brief The rest of the current line (without line break) and moves past it.
    std::string_view rest_of_line();
    //! \brief Before binary data: the rest of the line must be blank; moves past its break.
    void begin_binary(std::string_view what);
    //! \brief The next `n` raw bytes; fails if fewer remain.
    std::string_view bytes(std::uint64_t n, std::string_view what);

    //! \brief A saved position, to look ahead and come back.
    struct Mark {
        std::size_t pos, line, token_line;
    };
    [[nodiscard]] Mark mark() const noexcept { return {pos_, line_, token_line_}; }
    void reset(const Mark& m) noexcept {
        pos_ = m.pos;
        line_ = m.line;
        token_line_ = m.token_line;
    }

    // Strict number parsing of a token; errors point at token_line().
    [[nodiscard]] std::int64_t parse_int(std::string_view tok, std::string_view what) const;
    [[nodiscard]] std::uint64_t parse_count(std::string_view tok, std::string_view what) const;
    [[nodiscard]] double parse_double(std::string_view tok, std::string_view what) const;
    //! \brief An integer that must fit in 32 signed bits (labels, removal steps).
    [[nodiscard]] std::int32_t parse_int32(std::string_view tok, std::string_view what) const;

    std::int64_t int_token(std::string_view what) { return parse_int(token(what), what); }
    std::int64_t int_field(std::string_view what) { return parse_int(field(what), what); }
    std::uint64_t count_token(std::string_view what) { return parse_count(token(what), what); }
    std::uint64_t count_field(std::string_view what) { return parse_count(field(what), what); }
    double double_token(std::string_view what) { return parse_double(token(what), what); }
    double double_field(std::string_view what) { return parse_double(field(what), what); }
    std::int32_t int32_token(std::string_view what) { return parse_int32(token(what), what); }
    std::int32_t int32_field(std::string_view what) { return parse_int32(field(what), what); }

    //! \brief Fails unless `count` items of at least `min_bytes` bytes each (separators
    //! included) fit in the rest of the input. Error at token_line().
    void check_fits(std::uint64_t count, std::size_t min_bytes, std::string_view what) const;
    //! \brief A safe reserve() size: `count`, capped by what the rest of the input can hold.
    [[nodiscard]] std::size_t reserve_cap(std::uint64_t count, std::size_t min_bytes) const;

    [[noreturn]] void fail(std::size_t line, const std::string& problem) const;
    //! \brief Fails at token_line().
    [[noreturn]] void fail_here(const std::string& problem) const;
    //! \brief "unexpected end of file, expected WHAT" at last_line().
    [[noreturn]] void fail_eof(std::string_view what) const;

   private:
    void skip_blanks();
    std::string_view take_token();

    std::string_view text_;
    std::string name_;
    bool hash_comments_;
    std::size_t first_line_;
    std::size_t pos_ = 0;
    std::size_t line_;
    std::size_t token_line_;
};

//! \brief a * b, or nothing on overflow.
std::optional<std::uint64_t> checked_mul(std::uint64_t a, std::uint64_t b);

}  // namespace cautery::io_detail
