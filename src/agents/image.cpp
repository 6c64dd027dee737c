#include "prompts_to_pavement/agents/image.hpp"

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <array>

namespace p2p::agents {
namespace {

constexpr char kAlphabet[] = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";

}  // namespace

std::string base64Encode(const unsigned char* data, size_t size) {
  std::string out;
  out.reserve((size + 2) / 3 * 4);
  for (size_t i = 0; i < size; i += 3) {
    const unsigned int chunk = (static_cast<unsigned int>(data[i]) << 16) |
                               (i + 1 < size ? static_cast<unsigned int>(data[i + 1]) << 8 : 0) |
                               (i + 2 < size ? static_cast<unsigned int>(data[i + 2]) : 0);
    out.push_back(kAlphabet[(chunk >> 18) & 63]);
    out.push_back(kAlphabet[(chunk >> 12) & 63]);
    out.push_back(i + 1 < size ? kAlphabet[(chunk >> 6) & 63] : '=');
    out.push_back(i + 2 < size ? kAlphabet[chunk & 63] : '=');
  }
  return out;
}

std::vector<unsigned char> base64Decode(const std::string& text) {
  std::array<int, 256> value{};
  value.fill(-1);
  for (int i = 0; i < 64; ++i) value[static_cast<unsigned char>(kAlphabet[i])] = i;
  std::vector<unsigned char> out;
  out.reserve(text.size() / 4 * 3);
  unsigned int buffer = 0;
  int bits = 0;
  for (const char c : text) {
    const int v = value[static_cast<unsigned char>(c)];
    if (v < 0) continue;
    buffer = (buffer << 6) | static_cast<unsigned int>(v);
    bits += 6;
    if (bits >= 8) {
      bits -= 8;
      out.push_back(static_cast<unsigned char>((buffer >> bits) & 0xFF));
    }
  }
  return out;
}

Result<ImagePart> encodeJpegPart(const cv::Mat& frame_bgr, int width_px, ImageDetail detail,
                                 int jpeg_quality) {
  if (frame_bgr.empty()) return Error{ErrorKind::kConfig, "camera frame is empty"};
  cv::Mat frame = frame_bgr;
  if (width_px > 0 && frame.cols != width_px) {
    const int height_px = std::max(1, frame.rows * width_px / frame.cols);
    cv::resize(frame_bgr, frame, cv::Size(width_px, height_px), 0, 0, cv::INTER_AREA);
  }
  std::vector<unsigned char> jpeg;
  if (!cv::imencode(".jpg", frame, jpeg, {cv::IMWRITE_JPEG_QUALITY, jpeg_quality})) {
    return Error{ErrorKind::kConfig, "JPEG encoding of the camera frame failed"};
  }
  ImagePart part;
  part.data_url = "data:image/jpeg;base64," + base64Encode(jpeg.data(), jpeg.size());
  part.width_px = frame.cols;
  part.height_px = frame.rows;
  part.detail = detail;
  return part;
}

}  // namespace p2p::agents
