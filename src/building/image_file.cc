#include "building/image_file.h"

#include <stb_image.h>

#include <cctype>
#include <cmath>
#include <cstdint>
#include <limits>
#include <memory>

namespace snav::building {
namespace {

// A Netpbm header: P2 (ASCII grey), P5 (binary grey), P6 (binary RGB); stb_image reads P5
// and P6 but ignores maxval and zero-fills a short file, so these are read here.
struct Netpbm {
  char kind = 0;
  long long width = 0, height = 0, maxval = 0;
  std::size_t data = 0;  // offset of the first sample
};

bool is_netpbm(const std::string& b) {
  return b.size() >= 2 && b[0] == 'P' && (b[1] == '2' || b[1] == '5' || b[1] == '6');
}

// Skips blanks and comments from `i`; then reads a decimal number (at most `limit`).
bool netpbm_number(const std::string& b, std::size_t& i, long long limit, long long& v) {
  while (i < b.size()) {
    if (b[i] == '#') {
      while (i < b.size() && b[i] != '\n' && b[i] != '\r') ++i;
    } else if (std::isspace(static_cast<unsigned char>(b[i]))) {
      ++i;
    } else {
      break;
    }
  }
  if (i >= b.size() || !std::isdigit(static_cast<unsigned char>(b[i]))) return false;
  v = 0;
  while (i < b.size() && std::isdigit(static_cast<unsigned char>(b[i]))) {
    v = v * 10 + (b[i++] - '0');
    if (v > limit) return false;
  }
  return true;
}

bool netpbm_header(const std::string& b, Netpbm& h, std::string& why) {
  h.kind = b[1];
  std::size_t i = 2;
  // Each side is at most stb_image's own limit (2^24), the maximum grey value Netpbm's 65535.
  constexpr long long kMaxSide = 1 << 24;
  if (!netpbm_number(b, i, kMaxSide, h.width) || !netpbm_number(b, i, kMaxSide, h.height) ||
      !netpbm_number(b, i, 65535, h.maxval) || h.width <= 0 || h.height <= 0 || h.maxval <= 0) {
    why = std::string("has a malformed P") + h.kind +
          " header (want width, height and maximum value in 1..65535)";
    return false;
  }
  // One blank ends the header of a binary image; its samples follow.
  if (h.kind != '2') {
    if (i >= b.size() || !std::isspace(static_cast<unsigned char>(b[i]))) {
      why =
          std::string("has a malformed P") + h.kind + " header (no blank after the maximum value)";
      return false;
    }
    ++i;
  }
  h.data = i;
  return true;
}

unsigned char scaled(long long v, long long maxval) {
  return static_cast<unsigned char>(maxval == 255 ? v : std::lround(v * 255.0 / maxval));
}

bool decode_netpbm(const std::string& b, const Netpbm& h, Image& out, std::string& why) {
  out.width = static_cast<int>(h.width);
  out.height = static_cast<int>(h.height);
  out.channels = h.kind == '6' ? 3 : 1;
  const std::size_t samples = static_cast<std::size_t>(h.width) * h.height * out.channels;
  const std::string range = "0.." + std::to_string(h.maxval);
  if (h.kind == '2') {
    out.px.resize(samples);
    std::size_t i = h.data;
    for (std::size_t k = 0; k < samples; ++k) {
      long long v = 0;
      if (!netpbm_number(b, i, h.maxval, v)) {
        why = "is truncated or holds a value above its maximum: " + std::to_string(k) +
              " grey values in " + range + " read, fewer than the " + std::to_string(samples) +
              " its header promises";
        return false;
      }
      out.px[k] = scaled(v, h.maxval);
    }
    return true;
  }
  const std::size_t bytes_per = h.maxval > 255 ? 2 : 1;
  const std::size_t want = samples * bytes_per, have = b.size() - h.data;
  if (have < want) {
    why = "is truncated: its header promises " + std::to_string(h.width) + " x " +
          std::to_string(h.height) + " pixels (" + std::to_string(want) + " bytes), but only " +
          std::to_string(have) + " bytes follow";
    return false;
  }
  out.px.resize(samples);
  const auto* p = reinterpret_cast<const unsigned char*>(b.data()) + h.data;
  for (std::size_t k = 0; k < samples; ++k) {
    const long long v =
        bytes_per == 2 ? (static_cast<long long>(p[2 * k]) << 8) | p[2 * k + 1] : p[k];
    if (v > h.maxval) {
      why = "holds a sample of " + std::to_string(v) + " at pixel " +
            std::to_string(k / out.channels) + ", above its maximum value " +
            std::to_string(h.maxval);
      return false;
    }
    out.px[k] = scaled(v, h.maxval);
  }
  return true;
}

std::uint32_t big_endian(const std::string& b, std::size_t i) {
  const auto* p = reinterpret_cast<const unsigned char*>(b.data()) + i;
  return (std::uint32_t{p[0]} << 24) | (std::uint32_t{p[1]} << 16) | (std::uint32_t{p[2]} << 8) |
         p[3];
}

std::uint32_t little_endian(const std::string& b, std::size_t i) {
  const auto* p = reinterpret_cast<const unsigned char*>(b.data()) + i;
  return (std::uint32_t{p[3]} << 24) | (std::uint32_t{p[2]} << 16) | (std::uint32_t{p[1]} << 8) |
         p[0];
}

// A PNG's chunks all there, up to its IEND (stb_image decodes what a cut-off stream holds).
bool png_complete(const std::string& b, std::string& why) {
  std::size_t i = 8;
  for (int chunk = 0;; ++chunk) {
    if (b.size() - i < 12) {
      why = "is truncated: the PNG ends after " + std::to_string(chunk) +
            " chunks, before its IEND chunk";
      return false;
    }
    const std::uint64_t length = big_endian(b, i);
    const std::string type = b.substr(i + 4, 4);
    if (length > b.size() - i - 12) {
      why = "is truncated: the PNG ends inside its " + type + " chunk (chunk " +
            std::to_string(chunk + 1) + ")";
      return false;
    }
    i += 12 + length;
    if (type == "IEND") return true;
  }
}

// An uncompressed BMP holds its rows in full (stb_image zero-fills missing ones).
bool bmp_complete(const std::string& b, std::string& why) {
  if (b.size() < 34) {
    why = "is truncated: the BMP ends inside its header";
    return false;
  }
  const std::uint32_t offset = little_endian(b, 10), header = little_endian(b, 14);
  if (header < 40) return true;  // an old OS/2 header: left to stb_image
  const auto width = static_cast<std::int32_t>(little_endian(b, 18));
  const auto height = static_cast<std::int32_t>(little_endian(b, 22));
  const unsigned bpp = static_cast<unsigned char>(b[28]) | (static_cast<unsigned char>(b[29]) << 8);
  const std::uint32_t compression = little_endian(b, 30);
  if (compression != 0 && compression != 3) return true;  // run-length coded: no fixed size
  const std::uint64_t row =
      ((std::uint64_t{bpp} * std::abs(static_cast<long long>(width)) + 31) / 32) * 4;
  const std::uint64_t want = std::uint64_t{offset} + row * std::abs(static_cast<long long>(height));
  if (want > b.size()) {
    why = "is truncated: its header promises " + std::to_string(want) + " bytes, the file holds " +
          std::to_string(b.size());
    return false;
  }
  return true;
}

bool is_png(const std::string& b) { return b.rfind("\x89PNG\r\n\x1a\n", 0) == 0; }
bool is_bmp(const std::string& b) { return b.rfind("BM", 0) == 0; }

}  // namespace

bool image_size(const std::string& bytes, int& width, int& height, std::string& why) {
  if (is_netpbm(bytes)) {
    Netpbm h;
    if (!netpbm_header(bytes, h, why)) return false;
    width = static_cast<int>(h.width);
    height = static_cast<int>(h.height);
    return true;
  }
  if (bytes.size() > static_cast<std::size_t>(std::numeric_limits<int>::max())) {
    why = "is larger than 2 GiB";
    return false;
  }
  int n = 0;
  if (!stbi_info_from_memory(reinterpret_cast<const unsigned char*>(bytes.data()),
                             static_cast<int>(bytes.size()), &width, &height, &n)) {
    why = std::string("does not decode as an image (") + stbi_failure_reason() + ")";
    return false;
  }
  return true;
}

bool decode_image(const std::string& bytes, long long max_pixels, Image& out, std::string& why) {
  int w = 0, h = 0;
  if (!image_size(bytes, w, h, why)) return false;
  if (static_cast<long long>(w) * h > max_pixels) {
    why = "is " + std::to_string(w) + " x " + std::to_string(h) + " = " +
          std::to_string(static_cast<long long>(w) * h) + " pixels, above the limit of " +
          std::to_string(max_pixels);
    return false;
  }
  if (is_netpbm(bytes)) {
    Netpbm header;
    netpbm_header(bytes, header, why);
    return decode_netpbm(bytes, header, out, why);
  }
  if (is_png(bytes) && !png_complete(bytes, why)) return false;
  if (is_bmp(bytes) && !bmp_complete(bytes, why)) return false;
  int n = 0;
  std::unique_ptr<unsigned char, void (*)(void*)> px(
      stbi_load_from_memory(reinterpret_cast<const unsigned char*>(bytes.data()),
                            static_cast<int>(bytes.size()), &w, &h, &n, 0),
      stbi_image_free);
  if (!px) {
    why = std::string("does not decode as an image (") + stbi_failure_reason() + ")";
    return false;
  }
  out.width = w;
  out.height = h;
  out.channels = n;
  out.px.assign(px.get(), px.get() + static_cast<std::size_t>(w) * h * n);
  return true;
}

}  // namespace snav::building
