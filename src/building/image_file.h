// Images of maps and label truths, decoded strictly: the size read from the header before
// any pixel, PGM/PPM read here (maxval honoured, which stb_image ignores), and an image cut
// short refused instead of zero-filled.
#pragma once

#include <string>
#include <vector>

namespace snav::building {

struct Image {
  int width = 0, height = 0;
  int channels = 0;               // 1 grey, 2 grey + alpha, 3 RGB, 4 RGBA
  std::vector<unsigned char> px;  // rows top-down, `channels` samples a pixel, 0..255
};

/// The image's size from its header alone (PGM P2/P5, PPM P6, PNG, BMP and what else
/// stb_image reads). Returns false with `why` ("it ...") when the header is not an image's.
bool image_size(const std::string& bytes, int& width, int& height, std::string& why);

/// Decodes `bytes`. PGM/PPM samples are scaled from 0..maxval to 0..255. Returns false with
/// `why` ("it ...") for a malformed image, one that holds fewer pixels than its header
/// promises (PGM, PPM, PNG, BMP), or more than `max_pixels` pixels (checked on the header,
/// before decoding).
bool decode_image(const std::string& bytes, long long max_pixels, Image& out, std::string& why);

}  // namespace snav::building
