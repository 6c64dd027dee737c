#pragma once

#include <opencv2/core.hpp>

#include "prompts_to_pavement/agents/chat_client.hpp"

namespace p2p::agents {

/// Encodes a BGR frame as a JPEG `data:` URL, first resizing it to `width_px` (aspect kept;
/// 0 keeps the size). The part records the encoded size for token estimates.
Result<ImagePart> encodeJpegPart(const cv::Mat& frame_bgr, int width_px, ImageDetail detail,
                                 int jpeg_quality = 85);

/// Standard base64 (RFC 4648, with padding).
std::string base64Encode(const unsigned char* data, size_t size);

/// Decodes standard base64; characters outside the alphabet (line breaks) are skipped.
std::vector<unsigned char> base64Decode(const std::string& text);

}  // namespace p2p::agents
