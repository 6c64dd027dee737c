# Endpoint and per-agent settings of the Descriptor -> Planner -> Generator pipeline.
# Any OpenAI-compatible chat-completions server works (OpenAI, Ollama, llama.cpp server,
# vLLM). The default is the offline rule-based reference backend (`offline_agents`), which
# runs on this machine and needs no network and no API key.
endpoint:
  base_url: http://127.0.0.1:8765/v1
  model: p2p-rules-v1
  api_key_env: OPENAI_API_KEY     # name of the environment variable; unset is fine for local servers
  connect_timeout_ms: 2000
  total_timeout_ms: 60000
  max_retries: 2                  # retries after the first attempt (as openai-python)
  max_retry_after_s: 60           # a server's Retry-After above this falls back to backoff

pipeline:
  max_reasks: 2                   # Generator re-asks per sub-goal with the validator's messages
  prompts_dir: prompts            # relative to the package root
  catalog: trees/catalog.xml

# Per-agent overrides; unset keys inherit the endpoint's model, temperature 0.
agents:
  descriptor:
    temperature: 0
    max_tokens: 1200
    image_detail: low             # low | high (OpenAI image detail)
    image_width: 640              # frame is resized to this width before encoding; 0 keeps it
  planner:
    temperature: 0
    max_tokens: 600
  generator:
    temperature: 0
    max_tokens: 900

offline:
  port: 8765
