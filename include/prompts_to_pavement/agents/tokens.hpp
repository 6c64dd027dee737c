#pragma once

#include <string>

#include "prompts_to_pavement/agents/chat_client.hpp"

namespace p2p::agents {

/// Text tokens at about 4 characters per token (rounded up).
int estimateTextTokens(const std::string& text);

/// OpenAI's image rule: low detail costs the base; high detail fits the image in 2048x2048,
/// scales its shorter side down to 768, and adds a per-tile cost for each 512-px tile.
/// gpt-4o-mini: 2,833 base + 5,667 per tile; other models (gpt-4o rule): 85 + 170.
int estimateImageTokens(int width_px, int height_px, ImageDetail detail, const std::string& model);

/// Prompt tokens of a whole request: text of every message plus its images.
int estimatePromptTokens(const ChatRequest& request);

}  // namespace p2p::agents
