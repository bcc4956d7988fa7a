// The text layer's encodings (calibration/instrument/windows1252.h, delimited_text.h): every
// Windows-1252 byte becomes the character Windows shows for it (the 0x80-0x9F range too, where
// Latin-1 would give invisible controls); DecodeText rejects a non-UTF-8 line unless asked to
// decode it, and then lists the line; a NUL byte stays an error either way.
#include <gtest/gtest.h>

#include <string>

#include "calibration/instrument/delimited_text.h"
#include "calibration/instrument/windows1252.h"
#include "util/error.h"

namespace bpm {
namespace {

TEST(Windows1252ToUtf8, AsciiIsUnchanged) {
  EXPECT_EQ(Windows1252ToUtf8("Force (g)\tTime (sec)"), "Force (g)\tTime (sec)");
}

TEST(Windows1252ToUtf8, UpperHalfIsLatin1) {
  EXPECT_EQ(Windows1252ToUtf8("25 \xB0"
                              "C"),
            "25 \u00B0C");
  EXPECT_EQ(Windows1252ToUtf8("\xB5m"), "\u00B5m");
  EXPECT_EQ(Windows1252ToUtf8("\xA0"), "\u00A0");
  EXPECT_EQ(Windows1252ToUtf8("\xFF"), "\u00FF");
}

TEST(Windows1252ToUtf8, Range80To9FIsTheWindowsCharactersNotLatin1Controls) {
  EXPECT_EQ(Windows1252ToUtf8("\x80"), "\u20AC");  // euro sign
  EXPECT_EQ(Windows1252ToUtf8("\x96"), "\u2013");  // en dash
  EXPECT_EQ(Windows1252ToUtf8("\x93q\x94"), "\u201Cq\u201D");
  EXPECT_EQ(Windows1252ToUtf8("\x99"), "\u2122");  // trade mark
  EXPECT_EQ(Windows1252ToUtf8("\x9F"), "\u0178");  // Y with diaeresis
  // The five bytes Windows-1252 leaves undefined keep their value (as C1 controls).
  EXPECT_EQ(Windows1252ToUtf8("\x81\x8D\x8F\x90\x9D"), "\u0081\u008D\u008F\u0090\u009D");
}

TEST(Windows1252ToUtf8, EveryByteGivesValidUtf8ThatDecodeTextAccepts) {
  std::string all;
  for (int b = 1; b < 256; ++b)
    if (b != '\n' && b != '\r') all += static_cast<char>(b);
  const std::string utf8 = Windows1252ToUtf8(all);
  EXPECT_NO_THROW(DecodeText(utf8, "all.txt"));
}

TEST(DecodeText, NonUtf8LineIsRejectedByDefault) {
  try {
    DecodeText("a\nb \xB0\nc\n", "f.txt");
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(e.category(), ErrorCategory::kInput);
    EXPECT_NE(std::string(e.what()).find("f.txt:2: encoding: invalid UTF-8 (byte 0xB0 at byte "
                                         "offset 4)"),
              std::string::npos)
        << e.what();
  }
}

TEST(DecodeText, Windows1252LinesAreDecodedAndListedWithTheirFirstBadByte) {
  const TextLines t = DecodeText("ok \xC2\xB0\r\nb \xB0 \xB5\r\nc\r\nd\x96\r\n", "f.txt",
                                 NonUtf8Lines::kWindows1252);
  ASSERT_EQ(t.lines.size(), 4u);
  EXPECT_EQ(t.lines[0], "ok \u00B0");  // valid UTF-8 is left as it is
  EXPECT_EQ(t.lines[1], "b \u00B0 \u00B5");
  EXPECT_EQ(t.lines[3], "d\u2013");
  ASSERT_EQ(t.recoded.size(), 2u);
  EXPECT_EQ(t.recoded[0].line, 2);
  EXPECT_EQ(t.recoded[0].byte, 0xB0);
  EXPECT_EQ(t.recoded[0].offset, 9u);
  EXPECT_EQ(t.recoded[1].line, 4);
  EXPECT_TRUE(t.crlf);
}

TEST(DecodeText, LineNumbersCountBareCarriageReturnsAndTheBom) {
  const TextLines t = DecodeText(
      "\xEF\xBB\xBF"
      "a\rb\rc\xB0\r",
      "f.txt", NonUtf8Lines::kWindows1252);
  ASSERT_EQ(t.recoded.size(), 1u);
  EXPECT_EQ(t.recoded[0].line, 3);
  EXPECT_EQ(t.lines[2], "c\u00B0");
}

TEST(DecodeText, NulByteIsAnErrorEvenWhenDecodingWindows1252) {
  EXPECT_THROW(DecodeText(std::string("a\n\xB0\0", 4), "f.bin", NonUtf8Lines::kWindows1252), Error);
}

}  // namespace
}  // namespace bpm
