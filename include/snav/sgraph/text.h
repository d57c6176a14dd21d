// Text from input files that reaches terminals, file names, SVG and XML: UTF-8 decoding,
// a printable form for messages, and the test a name must pass.
#pragma once

#include <cstdio>
#include <string>

namespace snav::sgraph {

/// Decodes the UTF-8 sequence at `s[i]`: its length in bytes, with the code point in `cp`,
/// or 0 when the bytes there are not valid UTF-8 (overlong forms, surrogates and code
/// points above U+10FFFF are invalid too).
inline std::size_t decode_utf8(const std::string& s, std::size_t i, char32_t& cp) {
  const auto byte = [&](std::size_t k) { return static_cast<unsigned char>(s[k]); };
  const unsigned char b0 = byte(i);
  std::size_t n = 0;
  char32_t min = 0;
  if (b0 < 0x80) {
    cp = b0;
    return 1;
  } else if ((b0 & 0xe0) == 0xc0) {
    n = 2, cp = b0 & 0x1f, min = 0x80;
  } else if ((b0 & 0xf0) == 0xe0) {
    n = 3, cp = b0 & 0x0f, min = 0x800;
  } else if ((b0 & 0xf8) == 0xf0) {
    n = 4, cp = b0 & 0x07, min = 0x10000;
  } else {
    return 0;
  }
  if (i + n > s.size()) return 0;
  for (std::size_t k = 1; k < n; ++k) {
    if ((byte(i + k) & 0xc0) != 0x80) return 0;
    cp = (cp << 6) | (byte(i + k) & 0x3f);
  }
  if (cp < min || cp > 0x10ffff || (cp >= 0xd800 && cp <= 0xdfff)) return 0;
  return n;
}

/// C0 and C1 control characters and DEL: they move a terminal's cursor or start escape
/// sequences, and most of them are not allowed in XML.
inline bool is_control(char32_t cp) { return cp < 0x20 || (cp >= 0x7f && cp <= 0x9f); }

/// `s` safe to print: control characters and bytes of invalid UTF-8 as `\xNN`, so that a
/// hostile value in an input file cannot drive the terminal that shows the message.
inline std::string printable(const std::string& s) {
  std::string out;
  out.reserve(s.size());
  for (std::size_t i = 0; i < s.size();) {
    char32_t cp = 0;
    const std::size_t n = decode_utf8(s, i, cp);
    if (n == 0 || is_control(cp)) {
      for (std::size_t k = 0; k < (n ? n : 1); ++k) {
        char esc[8];
        std::snprintf(esc, sizeof esc, "\\x%02x", static_cast<unsigned char>(s[i + k]));
        out += esc;
      }
      i += n ? n : 1;
    } else {
      out.append(s, i, n);
      i += n;
    }
  }
  return out;
}

/// Why `s` cannot be a name (a room's, a suite's, a case's): it holds a control character
/// or is not valid UTF-8. Empty when it can.
inline std::string name_problem(const std::string& s) {
  for (std::size_t i = 0; i < s.size();) {
    char32_t cp = 0;
    const std::size_t n = decode_utf8(s, i, cp);
    char hex[16];
    if (n == 0) {
      std::snprintf(hex, sizeof hex, "0x%02x", static_cast<unsigned char>(s[i]));
      return "is not valid UTF-8 (byte " + std::string(hex) + " at offset " + std::to_string(i) +
             ")";
    }
    if (is_control(cp)) {
      std::snprintf(hex, sizeof hex, "U+%04X", static_cast<unsigned>(cp));
      return "holds a control character (" + std::string(hex) + " at offset " + std::to_string(i) +
             ")";
    }
    i += n;
  }
  return {};
}

}  // namespace snav::sgraph
