#include "prompts_to_pavement/agents/tokens.hpp"

#include <algorithm>
#include <cmath>

namespace p2p::agents {
namespace {

struct ImageTokenRule {
  int base;
  int per_tile;
};

ImageTokenRule ruleFor(const std::string& model) {
  if (model.find("gpt-4o-mini") != std::string::npos) return {2833, 5667};
  return {85, 170};
}

}  // namespace

int estimateTextTokens(const std::string& text) {
  return static_cast<int>((text.size() + 3) / 4);
}

int estimateImageTokens(int width_px, int height_px, ImageDetail detail, const std::string& model) {
  const ImageTokenRule rule = ruleFor(model);
  if (detail == ImageDetail::kLow || width_px <= 0 || height_px <= 0) return rule.base;
  double width = width_px;
  double height = height_px;
  const double fit = std::min(1.0, 2048.0 / std::max(width, height));
  width *= fit;
  height *= fit;
  const double shorten = std::min(1.0, 768.0 / std::min(width, height));
  width *= shorten;
  height *= shorten;
  const int tiles = static_cast<int>(std::ceil(width / 512.0) * std::ceil(height / 512.0));
  return rule.base + rule.per_tile * tiles;
}

int estimatePromptTokens(const ChatRequest& request) {
  int tokens = 0;
  for (const auto& message : request.messages) {
    tokens += estimateTextTokens(message.text);
    for (const auto& image : message.images) {
      tokens += estimateImageTokens(image.width_px, image.height_px, image.detail, request.model);
    }
  }
  return tokens;
}

}  // namespace p2p::agents
