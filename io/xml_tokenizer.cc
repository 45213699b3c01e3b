// XmlTokenizer: hand-written, single pass, no recursion, no allocation beyond attributes.
#include "io/xml_tokenizer.h"

#include <algorithm>
#include <cstdint>

#include "io/text_scanner.h"

namespace cautery::io_detail {

namespace {

bool is_xml_space(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\n'; }

bool is_name_char(char c) {
    return !is_xml_space(c) && c != '<' && c != '>' && c != '/' && c != '=' && c != '"' &&
           c != '\'' && c != '!' && c != '?' && c != '&';
}

void append_utf8(std::string& out, std::uint32_t cp) {
    if (cp < 0x80) {
        out += static_cast<char>(cp);
    } else if (cp < 0x800) {
        out += static_cast<char>(0xc0 | (cp >> 6));
        out += static_cast<char>(0x80 | (cp & 0x3f));
    } else if (cp < 0x10000) {
        out += static_cast<char>(0xe0 | (cp >> 12));
        out += static_cast<char>(0x80 | ((cp >> 6) & 0x3f));
        out += static_cast<char>(0x80 | (cp & 0x3f));
    } else {
        out += static_cast<char>(0xf0 | (cp >> 18));
        out += static_cast<char>(0x80 | ((cp >> 12) & 0x3f));
        out += static_cast<char>(0x80 | ((cp >> 6) & 0x3f));
        out += static_cast<char>(0x80 | (cp & 0x3f));
    }
}

}  // namespace

XmlTokenizer::XmlTokenizer(std::string_view text, std::string name)
    : text_(text), name_(std::move(name)) {}

void XmlTokenizer::fail(std::size_t line, const std::string& problem) const {
    throw ParseError(name_, line, problem);
}

void XmlTokenizer::advance(std::size_t new_pos) {
    new_pos = std::min(new_pos, text_.size());
    line_ += static_cast<std::size_t>(
        std::count(text_.begin() + static_cast<std::ptrdiff_t>(pos_),
                   text_.begin() + static_cast<std::ptrdiff_t>(new_pos), '\n'));
    pos_ = new_pos;
}

void XmlTokenizer::skip_space() {
    while (pos_ < text_.size() && is_xml_space(text_[pos_])) {
        if (text_[pos_] == '\n') ++line_;
        ++pos_;
    }
}

std::string_view XmlTokenizer::read_name() {
    const std::size_t start = pos_;
    while (pos_ < text_.size() && is_name_char(text_[pos_])) ++pos_;
    return text_.substr(start, pos_ - start);
}

std::string XmlTokenizer::decode_entities(std::string_view raw) const {
    std::string out;
    out.reserve(raw.size());
    for (std::size_t i = 0; i < raw.size(); ++i) {
        if (raw[i] != '&') {
            out += raw[i];
            continue;
        }
        const std::size_t semi = raw.find(';', i);
        const std::string_view ent =
            semi == std::string_view::npos ? std::string_view{} : raw.substr(i + 1, semi - i - 1);
        bool done = true;
        if (ent == "lt") {
            out += '<';
        } else if (ent == "gt") {
            out += '>';
        } else if (ent == "amp") {
            out += '&';
        } else if (ent == "quot") {
            out += '"';
        } else if (ent == "apos") {
            out += '\'';
        } else if (ent.size() >= 2 && ent.size() <= 8 && ent[0] == '#') {
            const bool hex = ent[1] == 'x' || ent[1] == 'X';
            std::uint32_t cp = 0;
            bool ok = ent.size() > (hex ? 2u : 1u);
            for (std::size_t k = hex ? 2 : 1; ok && k < ent.size(); ++k) {
                const char c = ent[k];
                int d = -1;
                if (c >= '0' && c <= '9') d = c - '0';
                if (hex && c >= 'a' && c <= 'f') d = c - 'a' + 10;
                if (hex && c >= 'A' && c <= 'F') d = c - 'A' + 10;
                ok = d >= 0;
                cp = cp * (hex ? 16 : 10) + static_cast<std::uint32_t>(d);
                ok = ok && cp <= 0x10ffff;
            }
            if (ok)
                append_utf8(out, cp);
            else
                done = false;
        } else {
            done = false;
        }
        if (done)
            i = semi;
        else
            out += '&';  // not an entity we know: keep it as it is
    }
    return out;
}

XmlEvent XmlTokenizer::next() {
    for (;;) {
        XmlEvent ev;
        ev.line = line_;
        if (pos_ >= text_.size()) {
            ev.kind = XmlEvent::Kind::kEof;
            return ev;
        }
        const std::string_view rest = text_.substr(pos_);
        if (rest.front() != '<') {
            const std::size_t lt = rest.find('<');
            const std::size_t len = lt == std::string_view::npos ? rest.size() : lt;
            ev.kind = XmlEvent::Kind::kText;
            ev.text = rest.substr(0, len);
            advance(pos_ + len);
            return ev;
        }
        auto skip_past = [&](std::string_view open, std::string_view close, const char* what) {
            const std::size_t end = rest.find(close, open.size());
            if (end == std::string_view::npos) fail(ev.line, std::string("unterminated ") + what);
            advance(pos_ + end + close.size());
            return rest.substr(open.size(), end - open.size());
        };
        if (rest.starts_with("<!--")) {
            skip_past("<!--", "-->", "comment");
            continue;
        }
        if (rest.starts_with("<?")) {
            skip_past("<?", "?>", "processing instruction");
            continue;
        }
        if (rest.starts_with("<![CDATA[")) {
            ev.kind = XmlEvent::Kind::kText;
            ev.text = skip_past("<![CDATA[", "]]>", "CDATA section");
            return ev;
        }
        if (rest.starts_with("<!")) {
            skip_past("<!", ">", "declaration");
            continue;
        }
        if (rest.starts_with("</")) {
            advance(pos_ + 2);
            ev.kind = XmlEvent::Kind::kEnd;
            ev.name = read_name();
            if (ev.name.empty()) fail(ev.line, "bad closing tag");
            skip_space();
            if (pos_ >= text_.size() || text_[pos_] != '>')
                fail(line_, "expected '>' to close </" + std::string(ev.name) + ">");
            ++pos_;
            return ev;
        }
        // A start tag.
        ++pos_;
        ev.kind = XmlEvent::Kind::kStart;
        ev.name = read_name();
        if (ev.name.empty()) fail(ev.line, "bad tag " + quote(rest.substr(0, 12)));
        for (;;) {
            skip_space();
            if (pos_ >= text_.size())
                fail(line_, "unexpected end of file inside <" + std::string(ev.name) + ">");
            const char c = text_[pos_];
            if (c == '>') {
                ++pos_;
                return ev;
            }
            if (c == '/') {
                if (pos_ + 1 >= text_.size() || text_[pos_ + 1] != '>')
                    fail(line_, "expected '/>' in <" + std::string(ev.name) + ">");
                pos_ += 2;
                ev.self_closing = true;
                return ev;
            }
            const std::size_t attr_line = line_;
            const std::string_view key = read_name();
            if (key.empty())
                fail(attr_line, "bad attribute syntax in <" + std::string(ev.name) + "> at " +
                                    quote(text_.substr(pos_, 12)));
            skip_space();
            if (pos_ >= text_.size() || text_[pos_] != '=')
                fail(attr_line, "expected '=' after attribute " + std::string(key));
            ++pos_;
            skip_space();
            if (pos_ >= text_.size() || (text_[pos_] != '"' && text_[pos_] != '\''))
                fail(attr_line, "expected a quoted value for attribute " + std::string(key));
            const char q = text_[pos_];
            const std::size_t close = text_.find(q, pos_ + 1);
            if (close == std::string_view::npos)
                fail(attr_line, "unterminated value of attribute " + std::string(key));
            const std::string_view raw = text_.substr(pos_ + 1, close - pos_ - 1);
            advance(close + 1);
            ev.attributes.push_back({key, decode_entities(raw)});
        }
    }
}

}  // namespace cautery::io_detail
