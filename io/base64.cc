// Base64 encoder and incremental, tolerant decoder.
#include "io/base64.h"

namespace cautery::io_detail {

namespace {

constexpr char kAlphabet[] = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";

int decode_char(char c) {
    if (c >= 'A' && c <= 'Z') return c - 'A';
    if (c >= 'a' && c <= 'z') return c - 'a' + 26;
    if (c >= '0' && c <= '9') return c - '0' + 52;
    if (c == '+') return 62;
    if (c == '/') return 63;
    return -1;
}

bool is_space(char c) {
    return c == ' ' || c == '\t' || c == '\r' || c == '\n' || c == '\v' || c == '\f';
}

// Writes the bytes held by `data_chars` (2..4) base64 characters accumulated in `acc`.
char* emit(std::uint32_t acc, int data_chars, char* w) {
    if (data_chars == 4) {
        *w++ = static_cast<char>((acc >> 16) & 0xff);
        *w++ = static_cast<char>((acc >> 8) & 0xff);
        *w++ = static_cast<char>(acc & 0xff);
    } else if (data_chars == 3) {
        acc >>= 2;
        *w++ = static_cast<char>((acc >> 8) & 0xff);
        *w++ = static_cast<char>(acc & 0xff);
    } else if (data_chars == 2) {
        acc >>= 4;
        *w++ = static_cast<char>(acc & 0xff);
    }
    return w;
}

}  // namespace

void base64_encode(std::string_view bytes, std::string& out) {
    out.reserve(out.size() + (bytes.size() + 2) / 3 * 4);
    std::size_t i = 0;
    for (; i + 3 <= bytes.size(); i += 3) {
        const std::uint32_t v = (static_cast<unsigned char>(bytes[i]) << 16) |
                                (static_cast<unsigned char>(bytes[i + 1]) << 8) |
                                static_cast<unsigned char>(bytes[i + 2]);
        out += kAlphabet[(v >> 18) & 63];
        out += kAlphabet[(v >> 12) & 63];
        out += kAlphabet[(v >> 6) & 63];
        out += kAlphabet[v & 63];
    }
    const std::size_t rest = bytes.size() - i;
    if (rest == 1) {
        const std::uint32_t v = static_cast<unsigned char>(bytes[i]) << 16;
        out += kAlphabet[(v >> 18) & 63];
        out += kAlphabet[(v >> 12) & 63];
        out += "==";
    } else if (rest == 2) {
        const std::uint32_t v = (static_cast<unsigned char>(bytes[i]) << 16) |
                                (static_cast<unsigned char>(bytes[i + 1]) << 8);
        out += kAlphabet[(v >> 18) & 63];
        out += kAlphabet[(v >> 12) & 63];
        out += kAlphabet[(v >> 6) & 63];
        out += '=';
    }
}

std::size_t Base64Decoder::feed(std::string_view text, std::string& out, bool& bad,
                                std::size_t max_bytes) {
    bad = false;
    // Room for everything `text` can hold (3 bytes per 4 characters, plus a pending block),
    // written through a pointer and trimmed at the end.
    const std::size_t base = out.size();
    std::size_t room = text.size() / 4 * 3 + 3;
    if (max_bytes >= base && max_bytes - base < room) room = max_bytes - base + 3;
    out.resize(base + room);
    char* const begin = out.data();
    char* w = begin + base;
    std::size_t stop = text.size();
    for (std::size_t i = 0; i < text.size(); ++i) {
        if (have_ == 0 && static_cast<std::size_t>(w - begin) >= max_bytes) {
            stop = i;
            break;
        }
        const char c = text[i];
        if (is_space(c)) continue;
        if (pad_ > 0) {
            if (c != '=') {
                bad = true;
                stop = i;
                break;
            }
            ++pad_;
            ++have_;
        } else if (c == '=') {
            if (have_ < 2) {
                bad = true;
                stop = i;
                break;
            }
            pad_ = 1;
            ++have_;
        } else {
            const int v = decode_char(c);
            if (v < 0) {
                bad = true;
                stop = i;
                break;
            }
            acc_ = (acc_ << 6) | static_cast<std::uint32_t>(v);
            ++have_;
        }
        if (have_ == 4) {
            w = emit(acc_, 4 - pad_, w);
            acc_ = 0;
            have_ = 0;
            pad_ = 0;
        }
    }
    out.resize(static_cast<std::size_t>(w - begin));
    return stop;
}

bool Base64Decoder::finish(std::string& out) {
    const int data_chars = have_ - pad_;
    const bool ok = have_ == 0 || data_chars >= 2;
    if (ok) {
        char buf[3];
        out.append(buf, static_cast<std::size_t>(emit(acc_, data_chars, buf) - buf));
    }
    acc_ = 0;
    have_ = 0;
    pad_ = 0;
    return ok;
}

}  // namespace cautery::io_detail
