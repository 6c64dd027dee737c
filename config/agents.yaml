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
  max_response_bytes: 1048576     # larger answers are refused while they arrive

pipeline:
  max_reasks: 4                   # re-asks with the exact problems, shared by all three agents
  deadline_ms: 30000              # the whole run: every agent, retry and re-ask
  max_subgoals: 8                 # a plan needs 1..max_subgoals sub-goals
  max_subtree_bytes: 65536        # bounds on one generated subtree
  max_subtree_depth: 12
  max_subtree_nodes: 200
  generator_concurrency: 8        # sub-goal requests in flight at once; joined in plan order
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

# A validated patch is rolled out in perturbed copies of the world the car perceives before
# it drives; it is swapped only when every copy passes, else its numeric ports are searched,
# then the agents are asked again with the findings, then the operator is called; the
# headless runner and the ROS trigger both do it. A verification takes seconds to minutes of
# wall time (docs/verification.md); verify: false swaps a validated
# patch unverified, for experiments.
verification:
  verify: true                    # false swaps each validated patch unverified
  copies: 16                      # copy 0 is the perceived world itself
  seed: 1                         # equal seeds give equal verdicts
  horizon_s: 60                   # sim seconds a rollout gives the patch to finish (a pass
                                  # that waits for oncoming traffic takes 40)
  rollout_batch_size: 0           # MPPI samples per iteration in a rollout; 0: the drive's own
                                  # (config/mppi.yaml: 1500; fewer stop at tight gaps the drive passes)
  screen_batch_size: 400          # a first, cheaper rollout of each copy: what it passes passes,
                                  # what it fails is rolled out again at rollout_batch_size; 0: none
  audit_screen: false             # also verify each patch without the screen and fail the run
                                  # where that decides otherwise (measures the screen)
  max_search_candidates: 8        # port settings tried when a copy fails
  unseen_traffic: true            # copies add traffic from beyond the LiDAR's range
  threads: 0                      # rollouts in parallel; 0: one per hardware thread

offline:
  port: 8765
