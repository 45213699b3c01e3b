// The io layer's internal pieces on their own: base64, the XML tokenizer, the text scanner
// and the node id map.
#include <gtest/gtest.h>

#include <string>

#include "io/base64.h"
#include "io/node_id_map.h"
#include "io/test_helpers.h"
#include "io/text_scanner.h"
#include "io/xml_tokenizer.h"

namespace cautery {
namespace {

using io_detail::Base64Decoder;
using io_detail::NodeIdMap;
using io_detail::Scanner;
using io_detail::XmlEvent;
using io_detail::XmlTokenizer;
using testing::fails_with;

std::string decode(std::string_view text, bool* ok = nullptr) {
    std::string out;
    Base64Decoder d;
    bool bad = false;
    d.feed(text, out, bad);
    const bool finished = d.finish(out);
    if (ok) *ok = !bad && finished;
    return out;
}

TEST(Base64, EncodesRfc4648Vectors) {
    const std::pair<const char*, const char*> vectors[] = {{"", ""},
                                                           {"f", "Zg=="},
                                                           {"fo", "Zm8="},
                                                           {"foo", "Zm9v"},
                                                           {"foob", "Zm9vYg=="},
                                                           {"fooba", "Zm9vYmE="},
                                                           {"foobar", "Zm9vYmFy"}};
    for (const auto& [plain, coded] : vectors) {
        std::string out;
        io_detail::base64_encode(plain, out);
        EXPECT_EQ(out, coded);
        EXPECT_EQ(decode(coded), plain);
    }
}

TEST(Base64, DecoderToleratesWhitespaceConcatenationAndMissingPadding) {
    EXPECT_EQ(decode(" Zm9v\n  YmFy \r\n"), "foobar");
    EXPECT_EQ(decode("Zg==Zm8=Zm9v"), "ffofoo");  // separately padded blocks
    EXPECT_EQ(decode("Zm8"), "fo");
    bool ok = true;
    decode("Z", &ok);
    EXPECT_FALSE(ok);
    decode("Zm9v*", &ok);
    EXPECT_FALSE(ok);
    decode("Z===", &ok);
    EXPECT_FALSE(ok);
    decode("Zg=x", &ok);
    EXPECT_FALSE(ok);
}

TEST(Base64, AllByteValuesRoundTrip) {
    std::string bytes;
    for (int i = 0; i < 256; ++i) bytes += static_cast<char>(i);
    for (std::size_t n = 0; n <= bytes.size(); n += 37) {
        std::string coded;
        io_detail::base64_encode(bytes.substr(0, n), coded);
        EXPECT_EQ(decode(coded), bytes.substr(0, n));
    }
}

TEST(Base64, FeedStopsAtRequestedSize) {
    std::string out;
    Base64Decoder d;
    bool bad = false;
    const std::string text = "Zm9vYmFyZm9v";
    const std::size_t stop = d.feed(text, out, bad, 3);
    EXPECT_EQ(out, "foo");
    EXPECT_EQ(stop, 4u);
}

TEST(XmlTokenizer, EventsAttributesAndLines) {
    XmlTokenizer x(
        "<?xml version='1.0'?>\n<a k=\"v &amp; &lt;w&gt; &#65;&#x42;\" j = 'q'>\n"
        "text<!-- c -->\n<b/></a>",
        "x.xml");
    XmlEvent e = x.next();
    ASSERT_EQ(e.kind, XmlEvent::Kind::kText);  // the line break after the declaration
    e = x.next();
    ASSERT_EQ(e.kind, XmlEvent::Kind::kStart);
    EXPECT_EQ(e.name, "a");
    EXPECT_EQ(e.line, 2u);
    ASSERT_NE(e.attribute("k"), nullptr);
    EXPECT_EQ(*e.attribute("k"), "v & <w> AB");
    EXPECT_EQ(*e.attribute("j"), "q");
    EXPECT_EQ(e.attribute("missing"), nullptr);
    e = x.next();
    EXPECT_EQ(e.kind, XmlEvent::Kind::kText);
    EXPECT_EQ(e.text, "\ntext");
    e = x.next();
    EXPECT_EQ(e.kind, XmlEvent::Kind::kText);
    EXPECT_EQ(e.line, 3u);
    e = x.next();
    EXPECT_EQ(e.kind, XmlEvent::Kind::kStart);
    EXPECT_EQ(e.name, "b");
    EXPECT_TRUE(e.self_closing);
    EXPECT_EQ(e.line, 4u);
    e = x.next();
    EXPECT_EQ(e.kind, XmlEvent::Kind::kEnd);
    EXPECT_EQ(e.name, "a");
    EXPECT_EQ(x.next().kind, XmlEvent::Kind::kEof);
}

// Character references written with lower-case hexadecimal digits, upper-case ones and decimal
// ones, beside the UTF-8 they stand for (written out here, not computed).
TEST(XmlTokenizer, HexadecimalCharacterReferences) {
    XmlTokenizer x("<a k=\"&#x6c;&#x4A;&#xe9;&#XFF;&#108;\"/>", "x.xml");
    const XmlEvent e = x.next();
    ASSERT_EQ(e.kind, XmlEvent::Kind::kStart);
    ASSERT_NE(e.attribute("k"), nullptr);
    EXPECT_EQ(*e.attribute("k"), "lJ\xC3\xA9\xC3\xBFl");
}

// Line breaks inside an attribute value count: the tag after it, and an error after it, are on
// the lines a reader of the file sees.
TEST(XmlTokenizer, LinesCountInsideAttributeValues) {
    XmlTokenizer x("<a k=\"1\n2\n3\">\n<b/></a>", "x.xml");
    EXPECT_EQ(x.next().line, 1u);
    EXPECT_EQ(x.next().kind, XmlEvent::Kind::kText);
    const XmlEvent b = x.next();
    EXPECT_EQ(b.name, "b");
    EXPECT_EQ(b.line, 4u);
    EXPECT_TRUE(fails_with(
        [] {
            XmlTokenizer y("<a\nk='x\ny'\nj=v>", "y.xml");
            y.next();
        },
        4, "expected a quoted value for attribute j"));
}

TEST(XmlTokenizer, LexicalErrors) {
    auto lex_all = [](std::string text) {
        return [text = std::move(text)] {
            XmlTokenizer x(text, "x.xml");
            while (x.next().kind != XmlEvent::Kind::kEof) {
            }
        };
    };
    EXPECT_TRUE(fails_with(lex_all("<a>\n<b k=\"v>\n"), 2, "unterminated value of attribute k"));
    EXPECT_TRUE(fails_with(lex_all("<a\n"), 2, "unexpected end of file inside <a>"));
    EXPECT_TRUE(fails_with(lex_all("\n<a k=v>"), 2, "expected a quoted value for attribute k"));
    EXPECT_TRUE(fails_with(lex_all("<![CDATA[ x"), 1, "unterminated CDATA section"));
    EXPECT_TRUE(fails_with(lex_all("< a>"), 1, "bad tag"));
    EXPECT_TRUE(fails_with(lex_all("<a></a"), 1, "expected '>' to close </a>"));
}

TEST(Scanner, TokensFieldsCommentsAndLines) {
    Scanner s("# head\n  1 2 # tail\r\n\n3\n", "s.txt", true);
    EXPECT_EQ(s.int_token("a"), 1);
    EXPECT_EQ(s.token_line(), 2u);
    EXPECT_EQ(s.int_field("b"), 2);
    s.end_line("b");
    EXPECT_TRUE(fails_with([&] { s.field("c"); }, 3, "missing c"));
    EXPECT_EQ(s.int_token("d"), 3);
    EXPECT_EQ(s.token_line(), 4u);
    EXPECT_TRUE(s.at_end());
    EXPECT_EQ(s.last_line(), 4u);
}

TEST(Scanner, StrictNumbers) {
    Scanner s("", "n.txt");
    EXPECT_EQ(s.parse_int("+7", "x"), 7);
    EXPECT_EQ(s.parse_double("-0", "x"), 0.0);
    EXPECT_TRUE(std::signbit(s.parse_double("-0", "x")));
    EXPECT_EQ(s.parse_double("+1.5e+3", "x"), 1500.0);
    EXPECT_EQ(s.parse_double(".5", "x"), 0.5);
    for (const char* bad : {"", "1x", "0x10", "+-1", "1 ", "--1", "1e", "one"})
        EXPECT_THROW(static_cast<void>(s.parse_double(bad, "x")), ParseError) << bad;
    for (const char* bad : {"1.0", "9223372036854775808", "+", "1e3"})
        EXPECT_THROW(static_cast<void>(s.parse_int(bad, "x")), ParseError) << bad;
    EXPECT_THROW(static_cast<void>(s.parse_count("-1", "x")), ParseError);
    EXPECT_THROW(static_cast<void>(s.parse_double("inf", "x")), ParseError);
}

TEST(Scanner, BytesAndBinaryBoundaries) {
    Scanner s(std::string_view("HEAD\n\x01\n\x02rest", 12), "b.bin");
    EXPECT_EQ(s.token("head"), "HEAD");
    s.end_line("head");
    EXPECT_EQ(s.bytes(3, "data"), std::string_view("\x01\n\x02", 3));
    EXPECT_EQ(s.line(), 3u);
    EXPECT_TRUE(
        fails_with([&] { s.bytes(5, "data"); }, 3, "unexpected end of file in binary data"));
}

TEST(Scanner, Utf8ByteOrderMarkIsSkipped) {
    Scanner s("\xEF\xBB\xBF$Nodes\n", "bom.msh");
    EXPECT_EQ(s.token("section"), "$Nodes");
}

TEST(NodeIdMap, DenseThenSparse) {
    NodeIdMap m;
    EXPECT_TRUE(m.add(5));
    EXPECT_TRUE(m.add(6));
    EXPECT_TRUE(m.add(7));
    EXPECT_FALSE(m.add(6));
    EXPECT_EQ(m.find(7), 2u);
    EXPECT_EQ(m.find(4), std::nullopt);
    EXPECT_TRUE(m.add(100));  // leaves the dense path
    EXPECT_TRUE(m.add(-3));
    EXPECT_FALSE(m.add(5));
    EXPECT_EQ(m.find(5), 0u);
    EXPECT_EQ(m.find(100), 3u);
    EXPECT_EQ(m.find(-3), 4u);
    EXPECT_EQ(m.find(8), std::nullopt);
    EXPECT_EQ(m.size(), 5u);
}

TEST(NodeIdMap, ExtremeIds) {
    NodeIdMap m;
    EXPECT_TRUE(m.add(INT64_MAX));
    EXPECT_TRUE(m.add(INT64_MIN));  // wraps modulo 2^64: still "next" on the dense path
    EXPECT_EQ(m.find(INT64_MIN), 1u);
    EXPECT_EQ(m.find(INT64_MIN + 1), std::nullopt);
    EXPECT_TRUE(m.add(0));
    EXPECT_EQ(m.find(0), 2u);
    EXPECT_EQ(m.find(INT64_MAX), 0u);
}

}  // namespace
}  // namespace cautery
