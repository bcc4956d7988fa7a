// Windows-1252 text to UTF-8, for the metadata lines of instrument exports saved by Windows
// software in the system code page (a degree sign 0xB0 or a micro sign 0xB5 in a header line):
// such a line is not UTF-8, and read as Windows-1252 it says what its author typed.
#pragma once

#include <string>
#include <string_view>

namespace bpm {

// Every byte of `bytes` as the Windows-1252 character it stands for, encoded in UTF-8. 0x00-0x7F
// are ASCII, 0xA0-0xFF are Latin-1 (U+00A0-U+00FF), 0x80-0x9F are the Windows characters
// (0x80 euro sign, 0x96 en dash, 0x99 trade mark, ...); the five bytes Windows-1252 leaves
// undefined (0x81, 0x8D, 0x8F, 0x90, 0x9D) become the C1 controls of the same value, as in the
// WHATWG Encoding Standard, so that no byte is lost.
std::string Windows1252ToUtf8(std::string_view bytes);

}  // namespace bpm
