// Internal: a small, tolerant XML tokenizer for .vtu files. Yields start tags (with decoded
// attribute values), end tags and text; skips comments, processing instructions and
// DOCTYPE; returns CDATA as text. It checks lexical structure only; nesting is the
// caller's business. Every problem is a ParseError with its line.
#pragma once

#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

#include "io/parse_error.h"

namespace cautery::io_detail {

struct XmlAttribute {
    std::string_view name;
    std::string value;  // entities decoded
};

struct XmlEvent {
    enum class Kind { kStart, kEnd, kText, kEof };
    Kind kind = Kind::kEof;
    std::string_view name;  // element name (start and end tags)
    std::vector<XmlAttribute> attributes;
    bool self_closing = false;  // <x/>
    std::string_view text;      // text or CDATA content, raw
    std::size_t line = 0;       // where the event starts (for text: its first byte)

    //! \brief The value of attribute `key`, or null.
    [[nodiscard]] const std::string* attribute(std::string_view key) const {
        for (const auto& a : attributes)
            if (a.name == key) return &a.value;
        return nullptr;
    }
};

class XmlTokenizer {
   public:
    XmlTokenizer(std::string_view text, std::string name);

    //! \brief The next event; kEof at the end of the text.
    XmlEvent next();

    [[nodiscard]] const std::string& name() const noexcept { return name_; }
    //! \brief The byte offset of the first unread byte, and its line.
    [[nodiscard]] std::size_t position() const noexcept { return pos_; }
    [[nodiscard]] std::size_t line() const noexcept { return line_; }
    [[nodiscard]] std::string_view text() const noexcept { return text_; }
    [[noreturn]] void fail(std::size_t line, const std::string& problem) const;

   private:
    void advance(std::size_t new_pos);  // moves to new_pos, counting line breaks
    void skip_space();
    std::string_view read_name();
    std::string decode_entities(std::string_view raw) const;

    std::string_view text_;
    std::string name_;
    std::size_t pos_ = 0;
    std::size_t line_ = 1;
};

}  // namespace cautery::io_detail
